skyweave_role(uav skyweave-uav)
