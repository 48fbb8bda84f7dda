// Mesh files (assimp) and convex hulls (qhull, reentrant C API).
#include "ltlmp/motion/mesh.hpp"

#include <ltlmp/detail/read_file.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tinyxml2.h>

// qset_r.h and mem_r.h declare their functions without C linkage.
extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "ltlmp/motion/errors.hpp"

namespace ltlmp::motion {
namespace {

// ---------------------------------------------------------------- helpers

// Library messages may span lines; ours are one line each.
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

std::string quoted(const std::filesystem::path& file) { return "mesh file '" + file.string() + "'"; }

Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) e(r, c) = static_cast<double>(m[r][c]);
  return Eigen::Affine3d(e);
}

// ---------------------------------------------------------------- reading

// Appends the triangle meshes of `node` and its subtree, `to_root` being the
// transform from the node's parent to the root's frame.
void collect(const aiScene& scene, const aiNode& node, const Eigen::Affine3d& to_root, Mesh& out) {
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& m = *scene.mMeshes[node.mMeshes[i]];
    // SortByPType has split mixed meshes: points and lines come as meshes of
    // their own, which collision geometry has no use for. (A triangulated
    // polygon mesh also has aiPrimitiveType_NGONEncodingFlag set.)
    if ((m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const aiVector3D& p = m.mVertices[v];
      out.vertices.push_back(
          to_root * Eigen::Vector3d(static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z)));
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;
      const std::uint32_t a = face.mIndices[0], b = face.mIndices[1], c = face.mIndices[2];
      // JoinIdenticalVertices turns sliver triangles into ones with a repeated
      // corner: they bound nothing.
      if (a == b || b == c || a == c) continue;
      out.triangles.push_back({base + a, base + b, base + c});
    }
  }
  for (unsigned i = 0; i < node.mNumChildren; ++i) {
    const aiNode& child = *node.mChildren[i];
    collect(scene, child, to_root * to_eigen(child.mTransformation), out);
  }
}

// assimp's Collada reader trusts what the file announces: it allocates a
// count="N" before reading the elements, a <p> holding anything but digits
// sends it round a loop that only ends when memory does, and an <accessor>
// reading past its array dereferences the empty array's null data (all three
// found by fuzz/targets/mesh.cpp, from 1 kB files). So an XML mesh is
// checked first: counts are unsigned integers, index lists hold unsigned
// integers and number arrays numbers, an array holds as many values as its
// count says (COLLADA 1.4.1, <float_array>), every accessor reads inside the
// array it names, and no count or index exceeds the file's size in bytes (no
// array of the file can have more elements than that).
void check_collada(const std::filesystem::path& file) {
  const std::string text = ltlmp::detail::read_file(file).value_or(std::string());
  const auto start = text.find_first_not_of(" \t\r\n");
  if (start == std::string::npos || text[start] != '<') return;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw GeometryError(quoted(file) + " is not XML: line " + std::to_string(doc.ErrorLineNum()) + ": " +
                        doc.ErrorStr());
  const std::uint64_t limit = text.size();
  auto refuse = [&](const tinyxml2::XMLElement& e, const std::string& what) {
    throw GeometryError(quoted(file) + " line " + std::to_string(e.GetLineNum()) + ": <" + e.Name() + "> " + what);
  };
  // An unsigned integer attribute (absent: `fallback`), at most `limit`.
  auto number = [&](const tinyxml2::XMLElement& e, const char* attribute, std::uint64_t fallback) {
    const char* c = e.Attribute(attribute);
    if (c == nullptr) return fallback;
    std::uint64_t n = 0;
    const char* q = c;
    for (; *q >= '0' && *q <= '9' && n <= limit; ++q) n = n * 10 + static_cast<std::uint64_t>(*q - '0');
    if (q == c || (*q != 0 && n <= limit))
      refuse(e, std::string(attribute) + "=\"" + c + "\" is not an unsigned integer");
    if (n > limit) refuse(e, std::string(attribute) + "=\"" + c + "\" is more elements than the file can hold");
    return n;
  };
  std::map<std::string, std::uint64_t, std::less<>> arrays;  // id -> values held
  std::vector<const tinyxml2::XMLElement*> accessors;
  auto check = [&](auto&& self, const tinyxml2::XMLElement& e) -> void {
    number(e, "count", 0);
    const std::string_view name = e.Name();
    const bool indices = name == "p" || name == "vcount" || name == "v" || name == "h" || name == "int_array";
    if (indices || name == "float_array") {
      const char* t = e.GetText();
      std::uint64_t n = 0, values = 0;
      bool in_value = false;
      for (const char* q = t ? t : ""; *q != 0; ++q) {
        const char ch = *q;
        const bool space = ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r';
        if (!space && !in_value) ++values;
        in_value = !space;
        if (ch >= '0' && ch <= '9') {
          n = n * 10 + static_cast<std::uint64_t>(ch - '0');
          if (indices && n > limit) refuse(e, "holds an index larger than the file can hold an array for");
          if (n > limit) n = limit + 1;  // a float's digits: any size
          continue;
        }
        n = 0;
        if (space) continue;
        if (!indices && std::string_view("+-.eEnNaAiIfF").find(ch) != std::string_view::npos) continue;
        refuse(e, indices ? "holds something other than unsigned integers" : "holds something other than numbers");
      }
      if (name == "float_array" || name == "int_array") {
        if (e.Attribute("count") == nullptr) refuse(e, "has no count");
        const std::uint64_t count = number(e, "count", 0);
        if (count != values)
          refuse(e, "count=\"" + std::to_string(count) + "\" but it holds " + std::to_string(values) + " values");
        if (const char* id = e.Attribute("id")) arrays[id] = values;
      }
    }
    if (name == "Name_array" || name == "IDREF_array" || name == "SIDREF_array" || name == "bool_array") {
      // Values of any text (skins, animations): only counted.
      std::uint64_t values = 0;
      bool in_value = false;
      for (const char* q = e.GetText() ? e.GetText() : ""; *q != 0; ++q) {
        const bool space = *q == ' ' || *q == '\t' || *q == '\n' || *q == '\r';
        if (!space && !in_value) ++values;
        in_value = !space;
      }
      if (const char* id = e.Attribute("id")) arrays[id] = values;
    }
    if (name == "accessor") accessors.push_back(&e);
    for (const auto* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) self(self, *c);
  };
  if (const auto* root = doc.RootElement()) check(check, *root);
  // Each accessor reads `count` elements, `stride` values apart from
  // `offset`, each element as many values as it has <param>s.
  for (const auto* a : accessors) {
    const char* source = a->Attribute("source");
    if (source == nullptr || source[0] != '#') refuse(*a, "names no array (source=\"#id\")");
    const auto array = arrays.find(std::string_view(source + 1));
    if (array == arrays.end()) refuse(*a, std::string("source=\"") + source + "\" names no array of the file");
    const std::uint64_t count = number(*a, "count", 0), stride = number(*a, "stride", 1),
                        offset = number(*a, "offset", 0);
    std::uint64_t params = 0;
    for (const auto* c = a->FirstChildElement("param"); c != nullptr; c = c->NextSiblingElement("param")) ++params;
    if (stride == 0 || params > stride) refuse(*a, "has a stride smaller than its " + std::to_string(params) + " params");
    // Each factor is at most the file's size: no overflow.
    if (count > 0 && offset + (count - 1) * stride + std::max<std::uint64_t>(params, 1) > array->second)
      refuse(*a, "reads " + std::to_string(count) + " elements of stride " + std::to_string(stride) + " from '" +
                     array->first + "', which holds " + std::to_string(array->second) + " values");
  }
}

// Whether every triangle of m lies on its hull's surface (its centre on one
// of the hull's planes, within a millionth of the mesh's size).
bool on_hull(const Mesh& m) {
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
  for (const auto& t : m.hull_triangles) {
    const Eigen::Vector3d& a = m.hull_vertices[t[0]];
    Eigen::Vector3d n = (m.hull_vertices[t[1]] - a).cross(m.hull_vertices[t[2]] - a);
    if (n.norm() == 0.0) continue;
    n.normalize();
    planes.emplace_back(n, n.dot(a));
  }
  const double eps = 1e-6 * std::max(1e-3, m.bounds.diagonal().norm());
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d c = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
    const bool on = std::any_of(planes.begin(), planes.end(),
                                [&](const auto& p) { return std::abs(p.first.dot(c) - p.second) <= eps; });
    if (!on) return false;
  }
  return true;
}

std::shared_ptr<Mesh> read_mesh(const std::filesystem::path& file, const std::string& resolved,
                                const Eigen::Vector3d& scale) {
  check_collada(file);
  Assimp::Importer importer;
  // Collision needs positions only: without normals, texture coordinates and
  // colours, JoinIdenticalVertices merges every corner that shares a position
  // (Collada and STL files otherwise repeat each vertex per face).
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS);
  // assimp 5.2 stores a Collada file's <unit meter> and its up_axis rotation
  // (to assimp's Y up) in the root node's transformation, nowhere else. ROS
  // and MoveIt keep the file's axes: with the rotation off, the root holds the
  // unit alone, which is applied below.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_RemoveComponent | aiProcess_Triangulate |
                                                              aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                                              aiProcess_ValidateDataStructure);
  if (scene == nullptr)
    throw GeometryError(quoted(file) + " could not be read: " + one_line(importer.GetErrorString()));
  if (scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0)
    throw GeometryError(quoted(file) + " has no triangles");

  // The root's translation and rotation are dropped, as ROS and MoveIt do
  // (they reset it); its scale is the Collada unit (1 for STL and OBJ), which
  // MoveIt applies, once, as a uniform factor.
  aiVector3D unit_scale, position;
  aiQuaternion rotation;
  scene->mRootNode->mTransformation.Decompose(unit_scale, rotation, position);
  const Eigen::Vector3d unit(static_cast<double>(unit_scale.x), static_cast<double>(unit_scale.y),
                             static_cast<double>(unit_scale.z));

  auto mesh = std::make_shared<Mesh>();
  mesh->source = resolved;
  collect(*scene, *scene->mRootNode, Eigen::Affine3d::Identity(), *mesh);
  if (mesh->triangles.empty()) throw GeometryError(quoted(file) + " has no triangles");

  const Eigen::Vector3d factor = unit.cwiseProduct(scale);
  mesh->bounds.setEmpty();
  for (auto& v : mesh->vertices) {
    v = v.cwiseProduct(factor);
    if (!v.allFinite()) throw GeometryError(quoted(file) + " has a vertex that is not finite");
    mesh->bounds.extend(v);
  }
  // A mirror (an odd number of negative factors) turns the triangles inside
  // out: their corners go the other way round to face outwards again.
  if (factor.x() * factor.y() * factor.z() < 0.0)
    for (auto& t : mesh->triangles) std::swap(t[1], t[2]);
  convex_hull(mesh->vertices, mesh->hull_vertices, mesh->hull_triangles, quoted(file));
  mesh->convex = on_hull(*mesh);
  return mesh;
}

// ---------------------------------------------------------------- cache

using CacheKey = std::tuple<std::string, double, double, double>;

struct Cache {
  std::mutex mutex;
  // Meshes live as long as the process: the header promises one read per
  // (canonical path, scale), and robot meshes are few and small.
  std::map<CacheKey, std::shared_ptr<const Mesh>> meshes;
  std::atomic<std::size_t> reads{0};
};

Cache& cache() {
  static Cache c;
  return c;
}

// ---------------------------------------------------------------- qhull

// A memory stream for qhull's messages, which it would otherwise print.
class MessageStream {
 public:
  MessageStream() : file_(open_memstream(&buffer_, &size_)) {}
  MessageStream(const MessageStream&) = delete;
  MessageStream& operator=(const MessageStream&) = delete;
  ~MessageStream() {
    if (file_ != nullptr) std::fclose(file_);
    std::free(buffer_);
  }
  FILE* file() const { return file_; }
  // The first line qhull wrote (its error message), if any.
  std::string first_line() const {
    if (file_ == nullptr) return {};
    std::fflush(file_);
    if (buffer_ == nullptr) return {};
    std::string text(buffer_, size_);
    text = text.substr(0, text.find('\n'));
    return one_line(text);
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_;
};

// qhull's state with its memory released on every path.
class Qhull {
 public:
  explicit Qhull(FILE* messages) : qh_(std::make_unique<qhT>()) { qh_zero(qh_.get(), messages); }
  Qhull(const Qhull&) = delete;
  Qhull& operator=(const Qhull&) = delete;
  ~Qhull() {
    int curlong = 0, totlong = 0;
    qh_freeqhull(qh_.get(), !qh_ALL);
    qh_memfreeshort(qh_.get(), &curlong, &totlong);
  }
  qhT* get() const { return qh_.get(); }

 private:
  std::unique_ptr<qhT> qh_;
};

// Runs qhull on `coords` (x y z per point) and writes its triangles, outward,
// over compact vertex ids. Returns qhull's exit code; `message` gets its error.
int run_qhull(std::vector<coordT>& coords, std::vector<Eigen::Vector3d>& hull_vertices,
              std::vector<std::array<std::uint32_t, 3>>& hull_triangles, std::string& message) {
  MessageStream messages;
  if (messages.file() == nullptr) {
    message = "cannot open a message stream";
    return qh_ERRother;
  }
  Qhull hull(messages.file());
  qhT* qh = hull.get();
  // "Qt": triangulated output (merged coplanar facets split into triangles).
  char command[] = "qhull Qt";
  const int exit_code = qh_new_qhull(qh, 3, static_cast<int>(coords.size() / 3), coords.data(), False, command,
                                     messages.file(), messages.file());
  if (exit_code != qh_ERRnone) {
    message = messages.first_line();
    return exit_code;
  }

  hull_vertices.clear();
  hull_triangles.clear();
  std::vector<std::int64_t> compact(qh->vertex_id, -1);
  for (vertexT* v = qh->vertex_list; v != nullptr && v->next != nullptr; v = v->next) {
    compact[v->id] = static_cast<std::int64_t>(hull_vertices.size());
    hull_vertices.emplace_back(v->point[0], v->point[1], v->point[2]);
  }
  for (facetT* f = qh->facet_list; f != nullptr && f->next != nullptr; f = f->next) {
    if (qh_setsize(qh, f->vertices) != 3) {
      message = "qhull returned a facet that is not a triangle";
      return qh_ERRqhull;
    }
    std::array<std::uint32_t, 3> t{};
    for (std::size_t k = 0; k < 3; ++k) {
      const auto* v = static_cast<const vertexT*>(f->vertices->e[k].p);
      t[k] = static_cast<std::uint32_t>(compact[v->id]);
    }
    const Eigen::Vector3d& a = hull_vertices[t[0]];
    const Eigen::Vector3d cross = (hull_vertices[t[1]] - a).cross(hull_vertices[t[2]] - a);
    // "Qt" may add zero-area triangles inside a merged facet: they cover
    // nothing and have no normal.
    if (cross.squaredNorm() == 0.0) continue;
    // qhull's vertex order has no orientation; its facet normal points out.
    const Eigen::Vector3d normal(f->normal[0], f->normal[1], f->normal[2]);
    if (cross.dot(normal) < 0.0) std::swap(t[1], t[2]);
    hull_triangles.push_back(t);
  }
  return qh_ERRnone;
}

}  // namespace

// ---------------------------------------------------------------- public

namespace {
// load_mesh's checks before any read; the canonical path, the cache's key.
std::string checked_path(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  // A negative factor mirrors the mesh (published descriptions mirror one
  // arm's meshes for the other: TIAGo++'s scale="1 -1 -1"); zero flattens it.
  if (!scale.allFinite() || (scale.array() == 0.0).any()) {
    std::ostringstream s;
    s << quoted(file) << ": scale (" << scale.x() << ' ' << scale.y() << ' ' << scale.z()
      << ") must be finite and non-zero";
    throw GeometryError(s.str());
  }
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw GeometryError(quoted(file) + " not found");
  if (!std::filesystem::is_regular_file(file, ec)) throw GeometryError(quoted(file) + " is not a regular file");
  std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
  if (ec) canonical = std::filesystem::absolute(file);
  return canonical.string();
}
}  // namespace

std::shared_ptr<const Mesh> read_mesh_file(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  return read_mesh(file, checked_path(file, scale), scale);
}

std::shared_ptr<const Mesh> load_mesh(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  CacheKey key{checked_path(file, scale), scale.x(), scale.y(), scale.z()};

  Cache& c = cache();
  {
    std::lock_guard lock(c.mutex);
    if (auto it = c.meshes.find(key); it != c.meshes.end()) return it->second;
  }
  // Read without the lock, so that threads loading different files do not
  // wait for each other; if another thread read the same file meanwhile,
  // its mesh is the one shared.
  std::shared_ptr<const Mesh> mesh = read_mesh(file, std::get<0>(key), scale);
  c.reads.fetch_add(1);
  std::lock_guard lock(c.mutex);
  return c.meshes.try_emplace(std::move(key), std::move(mesh)).first->second;
}

void convex_hull(std::span<const Eigen::Vector3d> points, std::vector<Eigen::Vector3d>& hull_vertices,
                 std::vector<std::array<std::uint32_t, 3>>& hull_triangles, const std::string& what,
                 bool thicken_flat) {
  // Distinct points only: qhull needs 4 that span a volume, and duplicates
  // only cost it time.
  std::vector<Eigen::Vector3d> unique(points.begin(), points.end());
  for (const auto& p : unique)
    if (!p.allFinite()) throw GeometryError(what + ": convex hull of a point that is not finite");
  auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
  };
  std::sort(unique.begin(), unique.end(), less);
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  if (unique.size() < 4)
    throw GeometryError(what + ": convex hull needs 4 distinct points, has " + std::to_string(unique.size()));

  // Principal axes: the thinnest extent tells a flat (or straight) set, which
  // qhull rejects, and its axis is the plane's normal.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : unique) centroid += p;
  centroid /= static_cast<double>(unique.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : unique) covariance += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(covariance);  // eigenvalues ascending
  auto extent = [&](const Eigen::Vector3d& axis) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : unique) {
      const double d = axis.dot(p - centroid);
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    return hi - lo;
  };
  constexpr double flat_tolerance = 1e-9;  // m, either side of the plane
  constexpr double thickening = 1e-6;      // m, either side of the plane
  const Eigen::Vector3d normal = axes.eigenvectors().col(0);
  if (extent(axes.eigenvectors().col(1)) <= 2 * flat_tolerance)
    throw GeometryError(what + ": convex hull of points on a line");

  auto coordinates = [&](bool thicken) {
    std::vector<coordT> coords;
    coords.reserve(unique.size() * (thicken ? 6 : 3));
    for (const auto& p : unique) {
      if (thicken) {
        for (const double side : {-thickening, thickening}) {
          const Eigen::Vector3d q = p + side * normal;
          coords.insert(coords.end(), {q.x(), q.y(), q.z()});
        }
      } else {
        coords.insert(coords.end(), {p.x(), p.y(), p.z()});
      }
    }
    return coords;
  };
  bool thicken = extent(normal) <= 2 * flat_tolerance;
  std::string message;
  int exit_code = qh_ERRsingular;
  if (!thicken) {
    std::vector<coordT> coords = coordinates(false);
    exit_code = run_qhull(coords, hull_vertices, hull_triangles, message);
    // qhull's own test may find flat what the principal axes did not.
    thicken = exit_code == qh_ERRsingular;
  }
  if (thicken) {
    if (!thicken_flat) throw GeometryError(what + ": convex hull of a flat point set");
    std::vector<coordT> coords = coordinates(true);
    exit_code = run_qhull(coords, hull_vertices, hull_triangles, message);
  }
  if (exit_code != qh_ERRnone) {
    hull_vertices.clear();
    hull_triangles.clear();
    throw GeometryError(what + ": convex hull failed (qhull: " + (message.empty() ? "error" : message) + ")");
  }
}

std::size_t meshes_read() { return cache().reads.load(); }

}  // namespace ltlmp::motion
