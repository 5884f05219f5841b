skyweave_role(env skyweave-env)
