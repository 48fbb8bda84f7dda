#include <ltlmp/sweep/provenance.hpp>

#include <ltlmp/detail/read_file.hpp>

#include <array>
#include <cstdint>
#include <fmt/core.h>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/sweep/sweep_file.hpp>

#include "revision.hpp"

namespace ltlmp::sweep {
namespace {

// FIPS 180-4: the first 32 bits of the fractional parts of the cube roots
// of the first 64 primes, and of the square roots of the first 8.
constexpr std::array<std::uint32_t, 64> kK{
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
constexpr std::array<std::uint32_t, 8> kH0{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                           0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};

constexpr std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

// One 64-byte block into the state h.
void compress(std::array<std::uint32_t, 8>& h, const unsigned char* block) {
  std::array<std::uint32_t, 64> w{};
  for (int t = 0; t < 16; ++t)
    w[t] = std::uint32_t{block[4 * t]} << 24 | std::uint32_t{block[4 * t + 1]} << 16 |
           std::uint32_t{block[4 * t + 2]} << 8 | std::uint32_t{block[4 * t + 3]};
  for (int t = 16; t < 64; ++t) {
    const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
    const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
    w[t] = w[t - 16] + s0 + w[t - 7] + s1;
  }
  std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], k = h[7];
  for (int t = 0; t < 64; ++t) {
    const std::uint32_t t1 = k + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + kK[t] + w[t];
    const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
    k = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  h[0] += a, h[1] += b, h[2] += c, h[3] += d, h[4] += e, h[5] += f, h[6] += g, h[7] += k;
}

std::map<std::string, std::string>& hash_cache() {
  static std::map<std::string, std::string> cache;
  return cache;
}
std::mutex& hash_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::string_view ltlmp_version() noexcept { return detail::kVersion; }
std::string_view ltlmp_revision() noexcept { return detail::kRevision; }

std::string sha256(std::string_view bytes) {
  std::array<std::uint32_t, 8> h = kH0;
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t n = bytes.size(), whole = n / 64 * 64;
  for (std::size_t i = 0; i < whole; i += 64) compress(h, p + i);
  // The tail, a 1 bit, zeros, and the length in bits (big-endian) in the
  // last 8 bytes of one or two blocks.
  std::array<unsigned char, 128> tail{};
  const std::size_t rest = n - whole;
  for (std::size_t i = 0; i < rest; ++i) tail[i] = p[whole + i];
  tail[rest] = 0x80;
  const std::size_t blocks = rest + 1 + 8 <= 64 ? 1 : 2;
  const std::uint64_t bits = static_cast<std::uint64_t>(n) * 8;
  for (int i = 0; i < 8; ++i) tail[blocks * 64 - 1 - i] = static_cast<unsigned char>(bits >> (8 * i));
  for (std::size_t b = 0; b < blocks; ++b) compress(h, tail.data() + 64 * b);
  std::string out;
  for (std::uint32_t x : h) out += fmt::format("{:08x}", x);
  return out;
}

std::string sha256_file(const std::filesystem::path& file) {
  const auto text = ltlmp::detail::read_file(file);
  if (!text) throw std::runtime_error(file.string() + ": cannot read it to hash it");
  return sha256(*text);
}

nlohmann::json provenance(const Run& run, const motion::World* world) {
  nlohmann::json inputs = nlohmann::json::object();
  const std::filesystem::path dir = std::filesystem::absolute(run.scenario).parent_path();
  std::vector<std::filesystem::path> files{run.scenario};
  if (world) files = world->inputs;
  for (const auto& f : files) {
    const std::string key = std::filesystem::absolute(f).lexically_normal().string();
    std::string hex;
    {
      std::lock_guard<std::mutex> lock(hash_mutex());
      auto& cache = hash_cache();
      auto it = cache.find(key);
      if (it == cache.end()) it = cache.emplace(key, sha256_file(f)).first;
      hex = it->second;
    }
    inputs[std::filesystem::absolute(f).lexically_normal().lexically_relative(dir.lexically_normal()).generic_string()] =
        "sha256:" + hex;
  }
  return {{"ltlmp", ltlmp_version()}, {"revision", ltlmp_revision()}, {"inputs", inputs}};
}

}  // namespace ltlmp::sweep
