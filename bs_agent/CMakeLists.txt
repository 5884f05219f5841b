skyweave_role(bs skyweave-bs)
