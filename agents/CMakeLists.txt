# The swarm model (no kernel), and apart from it the kernel-bound processes.
jamsim_library(jamsim_agents agents graph.cpp consensus.cpp link_model.cpp clustering.cpp
               connectivity.cpp random.cpp)
target_link_libraries(jamsim_agents PUBLIC Eigen3::Eigen Boost::boost)

# Generated networks, drawn states and gains from geometry (network.generate, docs/scenario.md).
jamsim_library(jamsim_agents_generate agents/generate generate/generate_network.cpp
               generate/network_weights.cpp generate/uniform_states.cpp generate/geometry_gains.cpp)
target_link_libraries(jamsim_agents_generate PUBLIC jamsim_agents)
# Draws, distances and gains round as docs/scenario.md writes them; a fused multiply-add would
# round once where the formula rounds twice.
set_source_files_properties(random.cpp generate/generate_network.cpp generate/uniform_states.cpp
                            generate/geometry_gains.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

jamsim_library(jamsim_agents_process agents/process process/swarm_process.cpp
               process/link_layer_process.cpp)
target_link_libraries(jamsim_agents_process PUBLIC jamsim_agents jamsim_kernel)
