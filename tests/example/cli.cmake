# The programs' command lines, run as a user would (label example): --help on stdout with exit 0,
# bad input exit 2 with a message naming the flag and nothing on stdout.
# acto_cli_test(name program status args [STDOUT texts] [STDERR texts]): '|' between arguments
# and between the texts that stdout / stderr must hold.
function(acto_cli_test name program status args)
  cmake_parse_arguments(T "" "STDOUT;STDERR" "" ${ARGN})
  set(checks -DPROGRAM=$<TARGET_FILE:${program}> "-DARGS=${args}" -DSTATUS=${status})
  if(DEFINED T_STDOUT)
    list(APPEND checks "-DSTDOUT=${T_STDOUT}")
  endif()
  if(DEFINED T_STDERR)
    list(APPEND checks "-DSTDERR=${T_STDERR}")
  endif()
  add_test(NAME example/${name} COMMAND ${CMAKE_COMMAND} ${checks} -P ${CMAKE_CURRENT_LIST_DIR}/check_cli.cmake)
  set_tests_properties(example/${name} PROPERTIES LABELS example TIMEOUT 300)
endfunction()

# acto_cli_help(program texts): the test <stem>_help of program acto_<stem>: --help exits 0 with
# "Usage: <program>" and each of `texts` on stdout.
function(acto_cli_help program texts)
  string(REGEX REPLACE "^acto_" "" stem ${program})
  acto_cli_test(${stem}_help ${program} 0 "--help" STDOUT "Usage: ${program}|${texts}")
endfunction()

# acto_cli_refused(name program args texts): bad input: exit 2, each of `texts` on stderr.
function(acto_cli_refused name program args texts)
  acto_cli_test(${name} ${program} 2 "${args}" STDERR "${texts}")
endfunction()

if(TARGET acto_crosslinked_network)
  set(_p acto_crosslinked_network)
  acto_cli_help(${_p} "--time REAL|simulated time (s) [default: 4]|--box REAL|[default: 2]|--seed INT|random seed [default: 1]")
  acto_cli_test(crosslinked_network_h ${_p} 0 "-h" STDOUT "Usage: acto_crosslinked_network")
  acto_cli_refused(crosslinked_network_positional ${_p} "abc"
    "acto_crosslinked_network: The following argument was not expected: abc|Run with --help")
  acto_cli_refused(crosslinked_network_negative ${_p} "-1" "The following argument was not expected: -1")
  acto_cli_refused(crosslinked_network_bad_flag ${_p} "--boxx|2" "were not expected:|--boxx")
  acto_cli_refused(crosslinked_network_box_zero ${_p} "--box|0" "--box = 0 is out of range: expected a value in (0, 1000]")
  acto_cli_refused(crosslinked_network_box_negative ${_p} "--box|-1" "--box = -1 is out of range")
  acto_cli_refused(crosslinked_network_box_text ${_p} "--box|abc" "--box = abc is not a number")
  acto_cli_refused(crosslinked_network_box_small ${_p} "--box|0.2"
    "--box = 0.2: fiber length (µm) = 0.5 is out of range")
  acto_cli_refused(crosslinked_network_time_missing ${_p} "--time" "--time")
  acto_cli_refused(crosslinked_network_time_inf ${_p} "--time|inf" "--time = inf is not finite")
  acto_cli_refused(crosslinked_network_seed_negative ${_p} "--seed|-1" "--seed = -1 is out of range")
  acto_cli_refused(crosslinked_network_threads_zero ${_p} "--threads|0" "--threads = 0 is out of range: expected an integer in [1, 1024]")
  # Two steps, the last one printed; "+0.008" as Cytosim and printf("%+g") write numbers.
  acto_cli_test(crosslinked_network_short_run ${_p} 0 "--time|+0.008|--seed|3" STDOUT
    "# time(s)  crosslinkers: free single double|    0.01    "
    STDERR "warning: time step 0.004 s is")
endif()

if(TARGET acto_thermal_filaments)
  set(_p acto_thermal_filaments)
  acto_cli_help(${_p} "--filaments INT|[default: 1000]|--time REAL|[default: 2]")
  acto_cli_refused(thermal_filaments_bad_flag ${_p} "--filament|10" "were not expected:|--filament")
  acto_cli_refused(thermal_filaments_count ${_p} "--filaments|0"
    "--filaments = 0 is out of range: expected an integer in [1, 1000000]")
  acto_cli_refused(thermal_filaments_time ${_p} "--time|0.001" "--time = 0.001 is out of range")
endif()

# --cym: a Cytosim configuration file run through the paper scene's factory, the flags beside it
# overriding it; a key acto cannot represent exits 2 with its file and line (docs/cytosim.md).
if(TARGET acto_paper_scene)
  set(_p acto_paper_scene)
  set(_cym ${CMAKE_CURRENT_SOURCE_DIR}/../fixtures/cytosim)
  acto_cli_test(paper_scene_cym_config ${_p} 0
    "--cym|${_cym}/config.cym|--time|0.008|--filaments|100|--out|${CMAKE_CURRENT_BINARY_DIR}/cym_config_run|--overwrite"
    STDOUT "simulated 0.01 s"
    STDERR "config.cym:98: key 'nb_frames' ignored (output only)|config.cym: current syntax|paper scene: 100 filaments, 250 crosslinkers, 250 motors, 250 multilinkers (V = 6), 1 um box, steric on, 2 steps, random anchors")
  acto_cli_test(paper_scene_cym_paper ${_p} 0
    "--cym|${_cym}/paper_2017.cym|--time|0.008|--filaments|50|--motors|50|--crosslinkers|50|--multilinkers|50|--seed|2|--out|${CMAKE_CURRENT_BINARY_DIR}/cym_paper_run|--overwrite"
    STDOUT "simulated 0.01 s"
    STDERR "paper_2017.cym:24: key 'display' ignored (display only)|paper_2017.cym:6: key 'random_seed' ignored (--seed given)|paper_2017.cym: 2017 syntax|no 'new' statement|paper scene: 50 filaments, 50 crosslinkers, 50 motors, 50 multilinkers (V = 6), 2 um box, steric on, 2 steps")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/cym_refused.cym "set simul system\n{\n    time_step = 0.004\n    dim = 2\n}\n")
  acto_cli_refused(paper_scene_cym_refused ${_p} "--cym|${CMAKE_CURRENT_BINARY_DIR}/cym_refused.cym|--out|${CMAKE_CURRENT_BINARY_DIR}/cym_refused_run"
    "cym_refused.cym:4: key 'dim' = 2 of simul 'system': acto's paper scene is three-dimensional (accepted: 3)")
  acto_cli_refused(paper_scene_cym_missing ${_p} "--cym|no/such.cym" "--cym|no/such.cym")
  acto_cli_refused(paper_scene_anchors_bad ${_p} "--anchors|hexagonal" "--anchors")
  acto_cli_refused(paper_scene_threads_text ${_p} "--threads|two" "--threads = two is not an integer")
  # The analysis's betweenness, as acto_order_parameters takes it (docs/recording.md; the columns
  # it adds: test_paper_scene.cpp).
  acto_cli_test(paper_scene_betweenness_help ${_p} 0 "--help" STDOUT
    "--betweenness exact|sampled|[default: exact]|--epsilon REAL|[default: 0.01]|--delta REAL|[default: 0.1]")
  acto_cli_refused(paper_scene_betweenness_bad ${_p} "--betweenness|approximate"
    "--betweenness = approximate: expected exact or sampled")
  acto_cli_refused(paper_scene_epsilon_bad ${_p} "--epsilon|0.9" "--epsilon = 0.9 is out of range: expected a value in [1e-04, 0.5]")
  acto_cli_refused(paper_scene_delta_bad ${_p} "--delta|0" "--delta = 0 is out of range: expected a value in [1e-06, 0.5]")
  acto_cli_refused(paper_scene_epsilon_text ${_p} "--epsilon|small" "--epsilon = small is not a number")
endif()

# The support headers themselves (acto_app/*: flags, run's exit statuses, output checks, progress).
if(TARGET acto_app_support)
  acto_test(test_app_support LABEL example SOURCES test_app_support.cpp)
  target_link_libraries(test_app_support PRIVATE acto_app_support)
endif()

# acto_compare_cytosim: acto's seeds beside Cytosim's reports of the same .cym file (docs/cytosim.md).
if(TARGET acto_compare_cytosim)
  set(_p acto_compare_cytosim)
  set(_cy ${CMAKE_CURRENT_SOURCE_DIR}/../fixtures/cytosim)
  acto_cli_help(${_p} "--cym|--cytosim|--seeds INT|--anchors")
  acto_cli_refused(compare_cytosim_no_dir ${_p} "--cym|${_cy}/config.cym|--cytosim|${_cy}/none" "--cytosim")
  acto_cli_refused(compare_cytosim_frame ${_p} "--cym|${_cy}/config.cym|--cytosim|${_cy}/reports|--frame|9" "--frame 9: not in")
  # One seed up to Cytosim's frame 1 (t = 1 s, 250 steps).
  acto_cli_test(compare_cytosim_frame1 ${_p} 0 "--cym|${_cy}/config.cym|--cytosim|${_cy}/reports|--seeds|1|--frame|1" STDOUT
    "| quantity at t = 1 s | acto, mean ± sd (1 seed, random anchors) | Cytosim || crosslinker hands bound |" STDERR "seed 1 done")
endif()
