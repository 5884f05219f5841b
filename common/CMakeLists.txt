# The model layers and what sits on them (layers.txt says what each may use); one library per
# folder, its files found by glob.
skyweave_layer(util DIRS util)
skyweave_layer(model DIRS model)
skyweave_layer(formation DIRS formation)
skyweave_layer(learn DIRS learn)
target_link_libraries(skyweave_learn PUBLIC Eigen3::Eigen)
skyweave_layer(bo DIRS bo)
# The EI maximizer: NLopt's C++ header wraps the C library (no NLopt::nlopt_cxx is exported).
target_link_libraries(skyweave_bo PUBLIC Eigen3::Eigen NLopt::nlopt)
# Intervals and tests over seeds for `skyweave experiment draw`: the standard library only.
skyweave_layer(stats DIRS stats)
skyweave_layer(io DIRS io)
# spdlog for fmt, which it brings along.
target_link_libraries(skyweave_io PUBLIC yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json)
skyweave_layer(protocol DIRS protocol)
