#pragma once
// Base64 (RFC 4648, standard alphabet, '=' padding) for the binary arrays a
// page carries (mesh vertices and triangle indices), and the little-endian
// packing the page's typed arrays read (internal to ltlmp::viewer).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ltlmp::viewer::detail {

// Appends the base64 text of `bytes` to `out` (4 characters per 3 bytes).
void append_base64(std::string& out, std::span<const std::uint8_t> bytes);
[[nodiscard]] std::string base64(std::span<const std::uint8_t> bytes);

// Little-endian bytes of IEEE float32 / uint16 / uint32 values, as a
// Float32Array / Uint16Array / Uint32Array over them reads on any browser
// (all little-endian).
void append_le(std::vector<std::uint8_t>& out, float v);
void append_le(std::vector<std::uint8_t>& out, std::uint16_t v);
void append_le(std::vector<std::uint8_t>& out, std::uint32_t v);

}  // namespace ltlmp::viewer::detail
