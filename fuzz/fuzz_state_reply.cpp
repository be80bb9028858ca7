// The co-simulation's swarm `state` reply (app/cosim/external_swarm.hpp): a peer may send any
// line; it is X[k+1] with the expected shape, or a PeerError. The first byte picks the shape.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/cosim/external_swarm.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > 64 * 1024) return -1;
  const Eigen::Index rows = 1 + (data[0] & 3);
  const Eigen::Index cols = 1 + ((data[0] >> 2) & 1);
  const std::string line(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const jamsim::State x = jamsim::parse_state_reply(line, 4, rows, cols, "fuzz swarm");
    // A reply that passes must have the promised shape and only finite numbers.
    if (x.rows() != rows || x.cols() != cols || !x.allFinite()) __builtin_trap();
  } catch (const jamsim::PeerError&) {
    // The promised refusal: the run aborts naming the peer and the field.
  }
  return 0;
}
