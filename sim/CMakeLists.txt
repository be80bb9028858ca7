# The discrete-event kernel, a leaf: it includes nothing else of this repository. `step` is
# simulated time alone, for the model code that needs Step but never the kernel.
add_library(jamsim_step INTERFACE)
set_target_properties(jamsim_step PROPERTIES EXPORT_NAME step)
add_library(jamsim::step ALIAS jamsim_step)
jamsim_expose(jamsim_step sim HEADERS step.hpp)

jamsim_library(jamsim_kernel sim kernel.cpp)
target_link_libraries(jamsim_kernel PUBLIC jamsim_step)
