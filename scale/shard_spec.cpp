#include "scale/shard_spec.h"

#include <charconv>

#include "core/errors.h"
#include "core/splitmix64.h"

namespace lblcheck::scale {

namespace {
bool parse_int(const std::string& s, int& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}
}  // namespace

std::string ShardId::name() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

ShardId parse_shard(const std::string& text, const std::string& option) {
  const size_t slash = text.find('/');
  ShardId id;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), id.index) ||
      !parse_int(text.substr(slash + 1), id.count)) {
    throw InputError(option, "expected K/N (shard K of N, K from 0), got '" + text + "'");
  }
  if (id.count < 1 || id.count > 100000)
    throw InputError(option, "N must be 1..100000, got " + std::to_string(id.count));
  if (id.index < 0 || id.index >= id.count) {
    throw InputError(option, "K must be 0.." + std::to_string(id.count - 1) +
                                 " (shards count from 0), got " + std::to_string(id.index));
  }
  return id;
}

int shard_of(const sweep::CellKey& key, int count) {
  const uint64_t h =
      splitmix64_hash(splitmix64_hash(splitmix64_hash(static_cast<uint64_t>(key.level)) ^
                                      static_cast<uint64_t>(key.ix)) ^
                      static_cast<uint64_t>(key.iy));
  return static_cast<int>(h % static_cast<uint64_t>(count));
}

std::string array_list(const std::vector<int>& indices) {
  std::string out;
  for (size_t i = 0; i < indices.size();) {
    size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(indices[i]);
    if (j > i) out += "-" + std::to_string(indices[j]);
    i = j + 1;
  }
  return out;
}

}  // namespace lblcheck::scale
