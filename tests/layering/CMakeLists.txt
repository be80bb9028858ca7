# The build enforces the layers: each probe includes one header from the layer above its
# library, and building it must fail because that header cannot be found. The last probe, built
# the same way with a downward include, shows that a probe does compile when the include is legal.
# The probes build in this build tree, so they take turns (RESOURCE_LOCK).
function(jamsim_layer_probe name lib header expect_failure)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(WRITE ${src} "#include \"${header}\"\nint jamsim_layer_probe_${name}() { return 0; }\n")
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${src})
  target_link_libraries(${name} PRIVATE ${lib})
  add_test(NAME Layering.${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${name})
  set_tests_properties(Layering.${name} PROPERTIES RESOURCE_LOCK jamsim_build_tree)
  if(expect_failure)
    string(REPLACE "." "\\." pattern "${header}: No such file or directory")
    set_tests_properties(Layering.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${pattern}")
  endif()
endfunction()

jamsim_layer_probe(KernelCannotIncludeTheSwarm jamsim_kernel agents/graph.hpp TRUE)
jamsim_layer_probe(SwarmModelCannotIncludeTheKernel jamsim_agents sim/kernel.hpp TRUE)
jamsim_layer_probe(SwarmModelCannotIncludeItsProcesses jamsim_agents agents/process/events.hpp TRUE)
jamsim_layer_probe(SwarmCannotIncludeThePlayers jamsim_agents players/snapshot.hpp TRUE)
jamsim_layer_probe(PlayersCannotIncludeTheKernel jamsim_players sim/kernel.hpp TRUE)
jamsim_layer_probe(PlayersCannotIncludeTheApplication jamsim_players app/scenario/scenario.hpp TRUE)
jamsim_layer_probe(GameCannotIncludeTheSearch jamsim_players_game players/search/rolling_horizon.hpp
                   TRUE)
jamsim_layer_probe(ScenarioCannotIncludeTheRun jamsim_scenario app/run/simulation.hpp TRUE)
jamsim_layer_probe(ProcessesMayIncludeTheKernelAndTheModel jamsim_players_process
                   players/process/player_process.hpp FALSE)
