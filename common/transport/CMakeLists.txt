# Transport-neutral pieces (messages, port, topology, in-process bus, common/protocol) and the Fast DDS adapter.
# Only dds/ includes Fast DDS headers.
file(GLOB transport_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/inprocess/*.cc ${PROJECT_SOURCE_DIR}/common/protocol/*.cc)
add_library(skyweave_transport STATIC ${transport_sources})
target_compile_options(skyweave_transport PRIVATE ${SKYWEAVE_WARNINGS})
target_link_libraries(skyweave_transport PUBLIC skyweave_msg skyweave_common)

file(GLOB dds_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dds/*.cc)
if(dds_sources)
  add_library(skyweave_dds STATIC ${dds_sources})
  target_compile_options(skyweave_dds PRIVATE ${SKYWEAVE_WARNINGS})
  target_link_libraries(skyweave_dds PUBLIC skyweave_transport fastrtps fastcdr Threads::Threads)
endif()
