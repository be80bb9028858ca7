# The swarm model (no kernel), and apart from it the kernel-bound processes.
jamsim_library(jamsim_agents agents graph.cpp consensus.cpp link_model.cpp clustering.cpp
               connectivity.cpp)
target_link_libraries(jamsim_agents PUBLIC Eigen3::Eigen Boost::boost)

jamsim_library(jamsim_agents_process agents/process process/swarm_process.cpp
               process/link_layer_process.cpp)
target_link_libraries(jamsim_agents_process PUBLIC jamsim_agents jamsim_kernel)
