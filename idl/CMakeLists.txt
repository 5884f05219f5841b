# fastddsgen turns every idl/*.idl into C++ types at build time, into the build tree only.
file(GLOB SKYWEAVE_IDL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/skyweave/msg)
set(gen_sources)
foreach(idl ${SKYWEAVE_IDL})
  get_filename_component(name ${idl} NAME_WE)
  set(outputs ${gen_dir}/${name}.h ${gen_dir}/${name}.cxx
              ${gen_dir}/${name}PubSubTypes.h ${gen_dir}/${name}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${FASTDDSGEN} -replace -d ${gen_dir} ${idl}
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
