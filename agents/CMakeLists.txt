add_library(jamsim_agents
  graph.cpp
  consensus.cpp
  link_model.cpp
  swarm_process.cpp
  link_layer_process.cpp
  clustering.cpp
  connectivity.cpp
)
target_link_libraries(jamsim_agents PUBLIC jamsim_kernel Eigen3::Eigen PRIVATE jamsim_warnings)
