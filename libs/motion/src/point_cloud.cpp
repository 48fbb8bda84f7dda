// Point clouds (point_cloud.hpp): PLY, PCD and XYZ readers, the voxel grid
// they are down-sampled to, and the distance field over its voxels.
#include "ltlmp/motion/point_cloud.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <tuple>
#include <unordered_set>

#include "ltlmp/motion/errors.hpp"

namespace ltlmp::motion {
namespace {

[[noreturn]] void bad(const std::filesystem::path& file, const std::string& what) {
  throw GeometryError("point cloud '" + file.string() + "': " + what);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// A scalar read from a binary record: its type's size and how to read it.
struct Scalar {
  enum class Kind { i8, u8, i16, u16, i32, u32, f32, f64 } kind = Kind::f32;
  [[nodiscard]] std::size_t size() const {
    switch (kind) {
      case Kind::i8:
      case Kind::u8: return 1;
      case Kind::i16:
      case Kind::u16: return 2;
      case Kind::i32:
      case Kind::u32:
      case Kind::f32: return 4;
      case Kind::f64: return 8;
    }
    return 4;
  }
  // The value at p (little-endian unless `big`).
  [[nodiscard]] double read(const unsigned char* p, bool big) const {
    unsigned char b[8];
    const std::size_t n = size();
    for (std::size_t i = 0; i < n; ++i) b[i] = big ? p[n - 1 - i] : p[i];
    switch (kind) {
      case Kind::i8: return static_cast<std::int8_t>(b[0]);
      case Kind::u8: return b[0];
      case Kind::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case Kind::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Kind::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case Kind::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Kind::f32: { float v; std::memcpy(&v, b, 4); return static_cast<double>(v); }
      case Kind::f64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }
};

std::optional<Scalar> ply_type(const std::string& t) {
  using K = Scalar::Kind;
  static const std::vector<std::pair<std::string, K>> names{
      {"char", K::i8},   {"int8", K::i8},     {"uchar", K::u8},   {"uint8", K::u8},   {"short", K::i16},
      {"int16", K::i16}, {"ushort", K::u16},  {"uint16", K::u16}, {"int", K::i32},    {"int32", K::i32},
      {"uint", K::u32},  {"uint32", K::u32},  {"float", K::f32},  {"float32", K::f32}, {"double", K::f64},
      {"float64", K::f64}};
  for (const auto& [n, k] : names)
    if (t == n) return Scalar{k};
  return std::nullopt;
}

// PLY (http://paulbourke.net/dataformats/ply/): the `vertex` element's x, y
// and z; other elements and properties are skipped (lists too).
std::vector<Eigen::Vector3d> read_ply(const std::filesystem::path& file, std::istream& in) {
  struct Property {
    std::string name;
    Scalar type;
    std::optional<Scalar> count;  // a list: its count's type
  };
  struct Element {
    std::string name;
    std::size_t count = 0;
    std::vector<Property> props;
  };
  std::string line;
  std::getline(in, line);
  if (line.rfind("ply", 0) != 0) bad(file, "not a PLY file (no 'ply' on its first line)");
  std::string format;
  std::vector<Element> elements;
  for (int n = 2;; ++n) {
    if (!std::getline(in, line)) bad(file, "the header has no end_header");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto w = words(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format" && w.size() >= 2) {
      format = w[1];
    } else if (w[0] == "element" && w.size() == 3) {
      Element e;
      e.name = w[1];
      try {
        e.count = std::stoull(w[2]);
      } catch (const std::exception&) {
        bad(file, "header line " + std::to_string(n) + ": element '" + w[1] + "' has count '" + w[2] + "'");
      }
      elements.push_back(e);
    } else if (w[0] == "property" && !elements.empty()) {
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        auto c = ply_type(w[2]), t = ply_type(w[3]);
        if (!c || !t) bad(file, "header line " + std::to_string(n) + ": unknown property type in '" + line + "'");
        p = {w[4], *t, c};
      } else if (w.size() == 3) {
        auto t = ply_type(w[1]);
        if (!t) bad(file, "header line " + std::to_string(n) + ": unknown property type '" + w[1] + "'");
        p = {w[2], *t, std::nullopt};
      } else {
        bad(file, "header line " + std::to_string(n) + ": malformed property '" + line + "'");
      }
      elements.back().props.push_back(p);
    } else {
      bad(file, "header line " + std::to_string(n) + ": unexpected '" + line + "'");
    }
  }
  const bool ascii = format == "ascii";
  const bool big = format == "binary_big_endian";
  if (!ascii && !big && format != "binary_little_endian")
    bad(file, "format '" + format + "' (expected ascii, binary_little_endian or binary_big_endian)");
  std::vector<Eigen::Vector3d> out;
  bool found = false;
  for (const Element& e : elements) {
    const bool vertex = e.name == "vertex";
    int ix = -1, iy = -1, iz = -1;
    for (std::size_t i = 0; i < e.props.size(); ++i) {
      if (e.props[i].name == "x") ix = static_cast<int>(i);
      if (e.props[i].name == "y") iy = static_cast<int>(i);
      if (e.props[i].name == "z") iz = static_cast<int>(i);
    }
    if (vertex) {
      found = true;
      if (ix < 0 || iy < 0 || iz < 0) bad(file, "the vertex element has no x, y and z properties");
      out.reserve(std::min<std::size_t>(e.count, std::size_t{1} << 20));  // a header may lie
    }
    for (std::size_t k = 0; k < e.count; ++k) {
      std::array<double, 3> xyz{0, 0, 0};
      if (ascii) {
        if (!std::getline(in, line)) bad(file, "ends after " + std::to_string(k) + " of " + std::to_string(e.count) + " " + e.name + " records");
        std::istringstream ls(line);
        for (std::size_t i = 0; i < e.props.size(); ++i) {
          std::size_t count = 1;
          if (e.props[i].count) {
            double c = 0;
            if (!(ls >> c)) bad(file, e.name + " " + std::to_string(k) + ": a list without its count");
            count = static_cast<std::size_t>(c);
          }
          for (std::size_t j = 0; j < count; ++j) {
            std::string tok;
            if (!(ls >> tok)) bad(file, e.name + " " + std::to_string(k) + ": fewer values than its properties");
            if (vertex && (static_cast<int>(i) == ix || static_cast<int>(i) == iy || static_cast<int>(i) == iz)) {
              char* end = nullptr;
              const double v = std::strtod(tok.c_str(), &end);
              if (end == tok.c_str() || *end != '\0')
                bad(file, "vertex " + std::to_string(k) + ": '" + tok + "' is not a number");
              xyz[static_cast<int>(i) == ix ? 0 : static_cast<int>(i) == iy ? 1 : 2] = v;
            }
          }
        }
      } else {
        for (std::size_t i = 0; i < e.props.size(); ++i) {
          std::size_t count = 1;
          unsigned char buf[8];
          if (e.props[i].count) {
            if (!in.read(reinterpret_cast<char*>(buf), static_cast<std::streamsize>(e.props[i].count->size())))
              bad(file, "ends inside " + e.name + " " + std::to_string(k));
            count = static_cast<std::size_t>(e.props[i].count->read(buf, big));
          }
          for (std::size_t j = 0; j < count; ++j) {
            if (!in.read(reinterpret_cast<char*>(buf), static_cast<std::streamsize>(e.props[i].type.size())))
              bad(file, "ends inside " + e.name + " " + std::to_string(k) + " of " + std::to_string(e.count));
            if (vertex && (static_cast<int>(i) == ix || static_cast<int>(i) == iy || static_cast<int>(i) == iz))
              xyz[static_cast<int>(i) == ix ? 0 : static_cast<int>(i) == iy ? 1 : 2] = e.props[i].type.read(buf, big);
          }
        }
      }
      if (vertex) out.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
    if (vertex) break;
  }
  if (!found) bad(file, "has no vertex element");
  return out;
}

// PCD v0.7 (PCL's format): FIELDS with x, y and z, DATA ascii or binary.
std::vector<Eigen::Vector3d> read_pcd(const std::filesystem::path& file, std::istream& in) {
  std::vector<std::string> fields, sizes, types, counts;
  std::size_t points = 0, width = 0, height = 1;
  bool have_points = false;
  std::string data, line;
  for (int n = 1;; ++n) {
    if (!std::getline(in, line)) bad(file, "the header has no DATA line");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    auto w = words(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string key = w[0];
    w.erase(w.begin());
    auto count_of = [&](const std::string& what) -> std::size_t {
      if (w.size() != 1) bad(file, "header line " + std::to_string(n) + ": " + what + " expects one number");
      try {
        return std::stoull(w[0]);
      } catch (const std::exception&) {
        bad(file, "header line " + std::to_string(n) + ": " + what + " '" + w[0] + "' is not a count");
      }
    };
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS") fields = w;
    else if (key == "SIZE") sizes = w;
    else if (key == "TYPE") types = w;
    else if (key == "COUNT") counts = w;
    else if (key == "WIDTH") width = count_of("WIDTH");
    else if (key == "HEIGHT") height = count_of("HEIGHT");
    else if (key == "POINTS") {
      points = count_of("POINTS");
      have_points = true;
    } else if (key == "DATA") {
      if (w.size() != 1) bad(file, "header line " + std::to_string(n) + ": DATA expects ascii or binary");
      data = w[0];
      break;
    } else {
      bad(file, "header line " + std::to_string(n) + ": unknown field '" + key + "'");
    }
  }
  if (!have_points) points = width * height;
  if (fields.empty()) bad(file, "the header has no FIELDS");
  if (counts.empty()) counts.assign(fields.size(), "1");
  if (sizes.size() != fields.size() || types.size() != fields.size() || counts.size() != fields.size())
    bad(file, "FIELDS, SIZE, TYPE and COUNT differ in length");
  struct Field {
    Scalar type;
    std::size_t count = 1;
  };
  std::vector<Field> fs;
  int ix = -1, iy = -1, iz = -1;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    using K = Scalar::Kind;
    const std::string t = types[i] + sizes[i];
    std::optional<K> k;
    if (t == "F4") k = K::f32;
    else if (t == "F8") k = K::f64;
    else if (t == "I1") k = K::i8;
    else if (t == "U1") k = K::u8;
    else if (t == "I2") k = K::i16;
    else if (t == "U2") k = K::u16;
    else if (t == "I4") k = K::i32;
    else if (t == "U4") k = K::u32;
    if (!k) bad(file, "field '" + fields[i] + "' has TYPE " + types[i] + " SIZE " + sizes[i]);
    std::size_t c = 1;
    try {
      c = std::stoull(counts[i]);
    } catch (const std::exception&) {
      bad(file, "field '" + fields[i] + "' has COUNT '" + counts[i] + "'");
    }
    if (c == 0 || c > 4096) bad(file, "field '" + fields[i] + "' has COUNT " + counts[i] + " (1 to 4096)");
    fs.push_back({Scalar{*k}, c});
    if (fields[i] == "x") ix = static_cast<int>(i);
    if (fields[i] == "y") iy = static_cast<int>(i);
    if (fields[i] == "z") iz = static_cast<int>(i);
  }
  if (ix < 0 || iy < 0 || iz < 0) bad(file, "FIELDS has no x, y and z");
  std::vector<Eigen::Vector3d> out;
  out.reserve(std::min<std::size_t>(points, std::size_t{1} << 20));  // a header may lie
  if (data == "ascii") {
    for (std::size_t k = 0; k < points; ++k) {
      if (!std::getline(in, line)) bad(file, "ends after " + std::to_string(k) + " of " + std::to_string(points) + " points");
      const auto w = words(line);
      std::array<double, 3> xyz{0, 0, 0};
      std::size_t at = 0;
      for (std::size_t i = 0; i < fs.size(); ++i)
        for (std::size_t j = 0; j < fs[i].count; ++j, ++at) {
          if (at >= w.size()) bad(file, "point " + std::to_string(k) + ": fewer values than its fields");
          if (j == 0 && (static_cast<int>(i) == ix || static_cast<int>(i) == iy || static_cast<int>(i) == iz)) {
            char* end = nullptr;
            const double v = std::strtod(w[at].c_str(), &end);
            if (end == w[at].c_str() || *end != '\0')
              bad(file, "point " + std::to_string(k) + ": '" + w[at] + "' is not a number");
            xyz[static_cast<int>(i) == ix ? 0 : static_cast<int>(i) == iy ? 1 : 2] = v;
          }
        }
      out.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  } else if (data == "binary") {
    std::size_t record = 0;
    for (const auto& f : fs) record += f.type.size() * f.count;
    std::vector<unsigned char> buf(record);
    for (std::size_t k = 0; k < points; ++k) {
      if (!in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(record)))
        bad(file, "ends after " + std::to_string(k) + " of " + std::to_string(points) + " points");
      std::array<double, 3> xyz{0, 0, 0};
      std::size_t off = 0;
      for (std::size_t i = 0; i < fs.size(); ++i) {
        if (static_cast<int>(i) == ix || static_cast<int>(i) == iy || static_cast<int>(i) == iz)
          xyz[static_cast<int>(i) == ix ? 0 : static_cast<int>(i) == iy ? 1 : 2] = fs[i].type.read(buf.data() + off, false);
        off += fs[i].type.size() * fs[i].count;
      }
      out.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  } else {
    bad(file, "DATA " + data + " (expected ascii or binary; binary_compressed is not read)");
  }
  return out;
}

// XYZ text: the first three numbers of each line; blank lines and '#'
// comments skipped.
std::vector<Eigen::Vector3d> read_xyz(const std::filesystem::path& file, std::istream& in) {
  std::vector<Eigen::Vector3d> out;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    const auto w = words(line);
    if (w.empty()) continue;
    if (w.size() < 3) bad(file, "line " + std::to_string(n) + ": expected x y z, got '" + line + "'");
    std::array<double, 3> xyz{};
    for (int i = 0; i < 3; ++i) {
      char* end = nullptr;
      xyz[static_cast<std::size_t>(i)] = std::strtod(w[static_cast<std::size_t>(i)].c_str(), &end);
      if (end == w[static_cast<std::size_t>(i)].c_str() || *end != '\0')
        bad(file, "line " + std::to_string(n) + ": '" + w[static_cast<std::size_t>(i)] + "' is not a number");
    }
    out.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  return out;
}

// One-dimensional squared distance transform (Felzenszwalb and
// Huttenlocher's lower envelope of parabolas): d[q] = min_p f[p] + (q - p)^2.
void distance_1d(const double* f, int n, double* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = (q - v[k]) * static_cast<double>(q - v[k]) + f[v[k]];
  }
}

}  // namespace

DistanceField::DistanceField(const std::vector<Eigen::Vector3d>& centres, double voxel, double margin,
                             std::size_t max_cells) {
  if (centres.empty()) return;
  Eigen::AlignedBox3d box;
  for (const auto& c : centres) box.extend(c);
  double g = voxel;
  Eigen::Vector3d lo, size;
  for (;;) {
    lo = box.min() - Eigen::Vector3d::Constant(margin + g);
    size = box.sizes() + Eigen::Vector3d::Constant(2 * (margin + g));
    nx_ = static_cast<int>(std::ceil(size.x() / g)) + 1;
    ny_ = static_cast<int>(std::ceil(size.y() / g)) + 1;
    nz_ = static_cast<int>(std::ceil(size.z() / g)) + 1;
    const double cells = static_cast<double>(nx_) * ny_ * nz_;
    if (cells <= static_cast<double>(max_cells)) break;
    g *= std::cbrt(cells / static_cast<double>(max_cells)) * 1.01;
  }
  spacing_ = static_cast<float>(g);
  inv_spacing_ = static_cast<float>(1.0 / g);
  origin_ = lo.cast<float>();
  // Query to its cell's centre, a voxel's centre to its cell's centre, and
  // the voxel's own half-diagonal: what the field's distance may overstate.
  const double slack = std::sqrt(3.0) * (g + 0.5 * voxel) + 1e-5;
  slack_ = static_cast<float>(slack);
  margin_ = static_cast<float>(std::max(0.0, margin - std::sqrt(3.0) * 0.5 * voxel));
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_ * nz_;
  const double far = 1e12;
  std::vector<double> f(n, far);
  auto at = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * ny_ + j) * nx_ + i; };
  for (const auto& c : centres) {
    const Eigen::Vector3d u = (c - lo) / g;
    f[at(static_cast<int>(std::lround(u.x())), static_cast<int>(std::lround(u.y())), static_cast<int>(std::lround(u.z())))] = 0;
  }
  const int m = std::max({nx_, ny_, nz_});
  std::vector<double> line(static_cast<std::size_t>(m)), out(static_cast<std::size_t>(m)), z(static_cast<std::size_t>(m) + 1);
  std::vector<int> v(static_cast<std::size_t>(m));
  auto pass = [&](int len, auto&& index, int a_n, int b_n) {
    for (int b = 0; b < b_n; ++b)
      for (int a = 0; a < a_n; ++a) {
        for (int q = 0; q < len; ++q) line[static_cast<std::size_t>(q)] = f[index(q, a, b)];
        distance_1d(line.data(), len, out.data(), v.data(), z.data());
        for (int q = 0; q < len; ++q) f[index(q, a, b)] = out[static_cast<std::size_t>(q)];
      }
  };
  pass(nx_, [&](int q, int a, int b) { return at(q, a, b); }, ny_, nz_);
  pass(ny_, [&](int q, int a, int b) { return at(a, q, b); }, nx_, nz_);
  pass(nz_, [&](int q, int a, int b) { return at(a, b, q); }, nx_, ny_);
  dist_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    dist_[i] = static_cast<float>(std::max(0.0, std::sqrt(std::min(f[i], far)) * g - slack));
}

float DistanceField::lower_bound(float x, float y, float z) const {
  if (dist_.empty()) return std::numeric_limits<float>::infinity();
  const float fx = (x - origin_.x()) * inv_spacing_ + 0.5F, fy = (y - origin_.y()) * inv_spacing_ + 0.5F,
              fz = (z - origin_.z()) * inv_spacing_ + 0.5F;
  if (!(fx >= 0 && fy >= 0 && fz >= 0 && fx < static_cast<float>(nx_) && fy < static_cast<float>(ny_) &&
        fz < static_cast<float>(nz_)))
    return margin_;
  const auto i = static_cast<std::size_t>(fx), j = static_cast<std::size_t>(fy), k = static_cast<std::size_t>(fz);
  return dist_[(k * static_cast<std::size_t>(ny_) + j) * static_cast<std::size_t>(nx_) + i];
}

std::shared_ptr<const PointCloud> make_point_cloud(const std::vector<Eigen::Vector3d>& points, double resolution,
                                                   const std::string& source) {
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw GeometryError("point cloud '" + source + "': resolution must be a positive distance (m)");
  if (points.empty()) throw GeometryError("point cloud '" + source + "': has no points");
  auto cloud = std::make_shared<PointCloud>();
  cloud->source = source;
  cloud->points_read = points.size();
  cloud->resolution = resolution;
  struct KeyHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
      return std::hash<std::int64_t>()(k[0] * 73856093 ^ k[1] * 19349663 ^ k[2] * 83492791);
    }
  };
  std::unordered_set<std::array<std::int64_t, 3>, KeyHash> occupied;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& p = points[i];
    if (!p.allFinite())
      throw GeometryError("point cloud '" + source + "': point " + std::to_string(i) + " is not finite (" +
                          std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")");
    // A robot's world is metres across; a kilometre off is a broken file
    // (and beyond 1e16 m a voxel's index no longer fits in 64 bits).
    if (p.cwiseAbs().maxCoeff() > 1e4)
      throw GeometryError("point cloud '" + source + "': point " + std::to_string(i) + " is " +
                          std::to_string(p.norm()) + " m from the origin (at most 10 km)");
    const std::array<std::int64_t, 3> k{static_cast<std::int64_t>(std::floor(p.x() / resolution)),
                                        static_cast<std::int64_t>(std::floor(p.y() / resolution)),
                                        static_cast<std::int64_t>(std::floor(p.z() / resolution))};
    occupied.insert(k);
  }
  cloud->voxels.reserve(occupied.size());
  for (const auto& k : occupied)
    cloud->voxels.emplace_back((static_cast<double>(k[0]) + 0.5) * resolution, (static_cast<double>(k[1]) + 0.5) * resolution,
                               (static_cast<double>(k[2]) + 0.5) * resolution);
  // A fixed order (the hash set's is not): by z, y, x.
  std::sort(cloud->voxels.begin(), cloud->voxels.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::tie(a.z(), a.y(), a.x()) < std::tie(b.z(), b.y(), b.x());
  });
  for (const auto& v : cloud->voxels) {
    cloud->bounds.extend(v - Eigen::Vector3d::Constant(resolution / 2));
    cloud->bounds.extend(v + Eigen::Vector3d::Constant(resolution / 2));
  }
  // 0.3 m around the voxels, a cell of the resolution's size or coarser: at
  // most 1,024 cells a voxel (a few points far apart need no fine grid), at
  // least 32,768, at most 8 million (32 MB).
  const std::size_t cells = std::clamp<std::size_t>(1024 * cloud->voxels.size(), std::size_t{1} << 15, 8'000'000);
  cloud->field = DistanceField(cloud->voxels, resolution, 0.3, cells);
  return cloud;
}

std::shared_ptr<const PointCloud> load_point_cloud(const std::filesystem::path& file, double resolution) {
  std::ifstream in(file, std::ios::binary);
  if (!in) bad(file, "cannot be read");
  const std::string ext = lower(file.extension().string());
  std::vector<Eigen::Vector3d> points;
  if (ext == ".ply") points = read_ply(file, in);
  else if (ext == ".pcd") points = read_pcd(file, in);
  else points = read_xyz(file, in);
  if (points.empty()) bad(file, "has no points");
  return make_point_cloud(points, resolution, file.string());
}

void write_ply(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& points) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw GeometryError("cannot write point cloud '" + file.string() + "'");
  out << "ply\nformat binary_little_endian 1.0\ncomment written by ltlmp\nelement vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const auto& p : points) {
    const float v[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
    char b[12];
    std::memcpy(b, v, 12);
    if constexpr (std::endian::native == std::endian::big)
      for (int i = 0; i < 3; ++i) std::reverse(b + 4 * i, b + 4 * i + 4);
    out.write(b, 12);
  }
  if (!out) throw GeometryError("cannot write point cloud '" + file.string() + "'");
}

}  // namespace ltlmp::motion
