// The co-simulation's endpoint text (app/cosim/peer_link.hpp, PeerEndpoint::parse): a Kind with a
// host and port or a path, or std::invalid_argument. The hello has its own target (fuzz_hello).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/cosim/peer_link.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return -1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const jamsim::PeerEndpoint ep = jamsim::PeerEndpoint::parse(text);
    if (ep.text != text) __builtin_trap();
  } catch (const std::invalid_argument&) {
    // The promised refusal; the loader turns it into an InputError at the key.
  }
  return 0;
}
