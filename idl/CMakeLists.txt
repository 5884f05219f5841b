# fastddsgen turns every idl/*.idl into C++ types at build time, into the build tree only, with
# their XTypes type objects (-typeobject): `skyweave record` decodes every sample through dynamic
# types built from them (they are not announced in discovery: docs/protocol.md, "Type objects",
# says what that broke). fastddsgen 2.3 makes every
# sample's constructor register the type objects again (a mutex and several map lookups per
# sample, 1024 nested rows in a Metrics sample); the sed line removes that call and the DDS adapter
# registers each type once (common/transport/dds/type_table.cc).
file(GLOB SKYWEAVE_IDL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/skyweave/msg)
set(gen_sources)
foreach(idl ${SKYWEAVE_IDL})
  get_filename_component(name ${idl} NAME_WE)
  set(outputs ${gen_dir}/${name}.h ${gen_dir}/${name}.cxx
              ${gen_dir}/${name}PubSubTypes.h ${gen_dir}/${name}PubSubTypes.cxx
              ${gen_dir}/${name}TypeObject.h ${gen_dir}/${name}TypeObject.cxx)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${FASTDDSGEN} -typeobject -replace -d ${gen_dir} ${idl}
    COMMAND sed -i -e "/^ *register${name}Types();$/d" ${gen_dir}/${name}.cxx
    DEPENDS ${idl}
    COMMENT "fastddsgen ${name}.idl"
    VERBATIM)
  list(APPEND gen_sources ${outputs})
endforeach()

add_library(skyweave_msg STATIC ${gen_sources})
# Consumers include "skyweave/msg/Slot.h"; the generated code includes its own headers by name.
target_include_directories(skyweave_msg PUBLIC ${CMAKE_CURRENT_BINARY_DIR} ${gen_dir})
target_link_libraries(skyweave_msg PUBLIC fastcdr fastrtps)
set_target_properties(skyweave_msg PROPERTIES POSITION_INDEPENDENT_CODE ON)
# clang (the fuzz build) in C++20 finds fastcdr's enum comparisons ambiguous with Fast DDS 2.9's
# bitmask operator== template (reversed candidates); the generated code is C++11 and builds as such.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set_target_properties(skyweave_msg PROPERTIES CXX_STANDARD 17)
endif()
