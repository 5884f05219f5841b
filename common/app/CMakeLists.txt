skyweave_layer(app)
# resolv: the reverse DNS lookup of `skyweave-uav --id auto` (replica_id.cc).
target_link_libraries(skyweave_app PUBLIC CLI11::CLI11 resolv)
