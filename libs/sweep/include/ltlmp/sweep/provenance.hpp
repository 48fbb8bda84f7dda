#pragma once
// Where a record comes from (docs/benchmarking.md, "Provenance"): the ltlmp
// that ran it (version and git revision) and a SHA-256 of every file its
// world was read from (the scenario, its geometry include, each arm's URDF
// and SRDF), so that shards run on edited scenes or another build are not
// merged into one experiment unnoticed (merge_records refuses mixed inputs
// unless told).
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace ltlmp::motion {
class World;
}

namespace ltlmp::sweep {

struct Run;

// "0.1.0".
std::string_view ltlmp_version() noexcept;
// The git revision the library was built from ("c31fcecd4a2b", with
// "-dirty" when the tree had uncommitted changes), or "unknown" (no git).
std::string_view ltlmp_revision() noexcept;

// The SHA-256 of some bytes or a file's, as 64 lower-case hex digits.
// sha256_file throws std::runtime_error naming the file it cannot read.
std::string sha256(std::string_view bytes);
std::string sha256_file(const std::filesystem::path& file);

// {"ltlmp": VERSION, "revision": REV, "inputs": {FILE: "sha256:HEX"}}: the
// files are world->inputs (the scenario file alone without a world), named
// relative to the scenario's folder so that the same scene elsewhere has the
// same provenance. Files are hashed once per process.
nlohmann::json provenance(const Run& run, const motion::World* world);

}  // namespace ltlmp::sweep
