#include "app/study/run_seed.hpp"

#include <algorithm>
#include <boost/uuid/detail/sha1.hpp>

#include "app/study/canonical.hpp"

namespace jamsim::study {

std::uint64_t sha1_prefix64(std::string_view bytes) {
  boost::uuids::detail::sha1 hash;
  hash.process_bytes(bytes.data(), bytes.size());
  boost::uuids::detail::sha1::digest_type digest;
  hash.get_digest(digest);
  // The digest is five 32-bit words, each the big-endian reading of four bytes of it.
  return (static_cast<std::uint64_t>(digest[0]) << 32) | static_cast<std::uint64_t>(digest[1]);
}

std::string seed_message(std::uint64_t study_seed, const std::vector<KeyValue>& point,
                         std::int64_t replication) {
  std::vector<const KeyValue*> sorted;
  for (const KeyValue& kv : point) sorted.push_back(&kv);
  std::sort(sorted.begin(), sorted.end(),
            [](const KeyValue* a, const KeyValue* b) { return a->key < b->key; });
  std::string out = "[";
  out += std::to_string(study_seed);
  out += ",{";
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (i > 0) out += ',';
    out += canonical_string(sorted[i]->key);
    out += ':';
    out += sorted[i]->value;
  }
  out += "},";
  out += std::to_string(replication);
  out += ']';
  return out;
}

std::uint64_t run_seed(std::uint64_t study_seed, const std::vector<KeyValue>& point,
                       std::int64_t replication) {
  return sha1_prefix64(seed_message(study_seed, point, replication));
}

std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view key) {
  std::string message = "[";
  message += std::to_string(run_seed);
  message += ',';
  message += canonical_string(key);
  message += ']';
  return sha1_prefix64(message);
}

}  // namespace jamsim::study
