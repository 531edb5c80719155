# acto_warnings(target): the project's warning set; -Werror when ACTO_WERROR is ON (CI).
function(acto_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(ACTO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# acto_program(name source...): an executable of the project's (example, tool, benchmark).
function(acto_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE acto::acto)
  acto_warnings(${name})
endfunction()
