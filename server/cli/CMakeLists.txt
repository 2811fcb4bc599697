# The gda executable. Each subcommand is one <name>_command.cc (globbed here)
# plus one GDA_REGISTER line in commands.cc.
file(GLOB GDA_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cc)
add_library(gda_cli_flags STATIC flags.cc world_flags.cc)
target_link_libraries(gda_cli_flags PUBLIC gda_world)
add_executable(gda main.cc commands.cc agent_flags.cc huge_pages.cc ${GDA_COMMAND_SOURCES})
set_target_properties(gda PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(gda PRIVATE gda_cli_flags gda_world gda_store_learning gda_store gda_http)
# Libraries of the agent join as they appear (parser, grounding, perception, dialog, ...).
foreach(lib gda_semantics gda_parser gda_grounding gda_perception gda_dialog gda_learning gda_sim gda_hit gda_report)
  if(TARGET ${lib})
    target_link_libraries(gda PRIVATE ${lib})
  endif()
endforeach()
# jemalloc as gda's malloc: gda serve spends a fifth less CPU per turn than on
# glibc's (scripts/loadtest --real 1; mimalloc made no difference). Not under
# the sanitizers, which bring their own allocator.
find_library(GDA_JEMALLOC NAMES jemalloc libjemalloc.so.2)
if(GDA_JEMALLOC AND NOT GDA_SANITIZE AND NOT GDA_FUZZ)
  target_link_libraries(gda PRIVATE ${GDA_JEMALLOC})
  find_path(GDA_JEMALLOC_INCLUDE_DIR jemalloc/jemalloc.h)
  if(GDA_JEMALLOC_INCLUDE_DIR)  # huge_pages.cc talks to it (without the header it does nothing)
    target_include_directories(gda PRIVATE ${GDA_JEMALLOC_INCLUDE_DIR})
    target_compile_definitions(gda PRIVATE GDA_JEMALLOC)
  endif()
elseif(NOT GDA_JEMALLOC)
  message(WARNING "gda links glibc's malloc: libjemalloc-dev not found (scripts/install-deps.sh)")
endif()
