// mesh2 { … } and solidray's obj_mesh { "file.obj" } extension: both fill a MeshData
// (geometry/mesh.hpp) that every copy of the object shares.

#include <fmt/format.h>
// tinyobjloader's implementation is compiled here, from Debian's header (libtinyobjloader-dev,
// its documented single-header use), rather than linked from libtinyobjloader.so: one shared
// library and its 132 symbol relocations fewer at every start of the program, for a reader
// that only obj_mesh uses (docs/performance.md). This file is its only user.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "scene/parser_construction.hpp"
#include "scene/parser_impl.hpp"

namespace solidray {

MeshDesc Parser::finish_mesh(std::shared_ptr<MeshData> data, const Where& at) {
  MeshDesc m;
  try {
    m.degenerate = data->finish();
  } catch (const std::invalid_argument& e) {
    error(at, e.what());
  }
  if (data->triangle_count() == 0) error(at, "this mesh has no triangle that is not degenerate");
  m.data = std::move(data);
  return m;
}

// The fast path for the lists of a large mesh2. A literal vector of 2 or 3 plain numbers,
// each with an optional sign — `<n, n, n>` — followed by ',' or '}' is read straight from
// the lexer, without the expression evaluator. It gives what the full parser gives, because
// numbers and symbols are never directives, macro calls or array names (so reading them
// raw from the current frame is what fetch() would do), `-x` is negated as parse_unary()
// negates it, and neither ',' nor '}' can continue an expression after the '>'. Anything
// else — an identifier, an operator, a fourth component, the end of a macro body or include
// file — makes it return nullopt having consumed nothing beyond peek(), and the caller
// reads the vector with the full parser.
std::optional<Vec3> Parser::literal_vector() {
  if (!peek()->is_symbol("<") || lookahead_deferred_) return std::nullopt;
  const Frame& f = frame();
  TextPos pos = f.pos;  // just after the '<' in the lookahead
  double c[3] = {0, 0, 0};
  int n = 0;
  while (true) {
    // Lexed without the token cache: these are read once, and storing each would cost more
    // than the lexing.
    Token t = lex(f, pos, true);
    const bool negative = t.is_symbol("-");
    if (negative || t.is_symbol("+")) t = lex(f, t.end, true);
    if (t.kind != TokenKind::number || n == 3) return std::nullopt;
    c[n++] = negative ? -t.number : t.number;
    const Token separator = lex(f, t.end, true);
    pos = separator.end;
    if (separator.is_symbol(">")) break;
    if (!separator.is_symbol(",")) return std::nullopt;
  }
  if (n < 2) return std::nullopt;
  const Token after = lex(f, pos);
  if (!after.is_symbol(",") && !after.is_symbol("}")) return std::nullopt;
  frame().pos = pos;
  lookahead_.reset();
  return Vec3{c[0], c[1], c[2]};  // a 2-vector's z is 0, as Numeric::as_vec3 has it
}

Vec3 Parser::parse_mesh_vector(std::string_view what) {
  if (const auto v = literal_vector()) return *v;
  return parse_vector(what);
}

// mesh2 { vertex_vectors { n, <v>… } [normal_vectors { n, <n>… }] [uv_vectors { n, <uv>… }]
//         [texture_list { n, texture { … }… }] face_indices { n, <a,b,c> [, t [, t, t]]… }
//         [normal_indices { n, <a,b,c>… }] [uv_indices { … }] [inside_vector <v>] modifiers }
MeshDesc Parser::parse_mesh2_body(TokenRef keyword) {
  auto data = std::make_shared<MeshData>();
  std::size_t normal_count = 0, uv_count = 0;
  bool have_faces = false, have_normal_indices = false, have_uv_indices = false;
  bool any_face_texture = false;
  std::vector<Texture> textures;
  auto count_of = [&](const char* block) {
    const Where at = peek().where();
    const double n = parse_float(fmt::format("the number of {}", block));
    if (!(n >= 0) || n != std::floor(n) || n > 1e9) error(at, fmt::format("the number of {} must be a whole number ≥ 0", block));
    return static_cast<std::size_t>(n);
  };
  auto close_block = [&](const char* block, std::size_t expected, std::size_t got) {
    const Where at = peek().where();
    if (!peek()->is_symbol("}") || got != expected)
      error(at, fmt::format("{} says {} entries but {} were given", block, expected,
                            peek()->is_symbol("}") ? got : got + 1));
    next();
  };
  auto index_vector = [&](const char* what, std::size_t range) {
    const Where at = peek().where();
    const Vec3 v = parse_mesh_vector(what);
    std::array<std::uint32_t, 3> r{};
    for (int k = 0; k < 3; ++k) {
      const double x = v[k];
      if (!(x >= 0) || x != std::floor(x) || x >= static_cast<double>(range))
        error(at, fmt::format("{} {} is out of range (0 to {})", what, x, range == 0 ? 0 : range - 1));
      r[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(x);
    }
    return r;
  };
  while (peek()->kind == TokenKind::identifier) {
    const std::string item = peek()->text;
    if (item == "vertex_vectors") {
      next();
      expect("{", item);
      const std::size_t n = count_of("vertex_vectors");
      data->vertices.reserve(3 * n + 1);
      std::size_t i = 0;
      for (; i < n && !peek()->is_symbol("}"); ++i) {
        accept(",");
        data->add_vertex(parse_mesh_vector("a mesh2 vertex"));
      }
      accept(",");
      close_block("vertex_vectors", n, i);
    } else if (item == "normal_vectors") {
      next();
      expect("{", item);
      const std::size_t n = count_of("normal_vectors");
      data->normals.reserve(3 * n);
      std::size_t i = 0;
      for (; i < n && !peek()->is_symbol("}"); ++i) {
        accept(",");
        const Vec3 v = parse_mesh_vector("a mesh2 normal");
        data->normals.insert(data->normals.end(),
                             {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
      }
      accept(",");
      close_block("normal_vectors", n, i);
      normal_count = n;
    } else if (item == "uv_vectors") {
      next();
      expect("{", item);
      const std::size_t n = count_of("uv_vectors");
      data->uvs.reserve(2 * std::min<std::size_t>(n, 1u << 22));  // a count is not yet a list
      std::size_t i = 0;
      for (; i < n && !peek()->is_symbol("}"); ++i) {
        accept(",");
        const Vec3 uv = parse_mesh_vector("a mesh2 uv vector");
        data->uvs.insert(data->uvs.end(), {static_cast<float>(uv.x), static_cast<float>(uv.y)});
      }
      accept(",");
      close_block("uv_vectors", n, i);
      uv_count = n;
    } else if (item == "uv_indices") {
      next();
      expect("{", item);
      const std::size_t n = count_of("uv_indices");
      data->uv_indices.reserve(3 * std::min<std::size_t>(n, 1u << 22));
      std::size_t i = 0;
      for (; i < n && !peek()->is_symbol("}"); ++i) {
        accept(",");
        const auto f = index_vector("a mesh2 uv index", uv_count);
        data->uv_indices.insert(data->uv_indices.end(), f.begin(), f.end());
      }
      accept(",");
      close_block("uv_indices", n, i);
      have_uv_indices = true;
    } else if (item == "texture_list") {
      next();
      expect("{", item);
      const std::size_t n = count_of("texture_list");
      textures.reserve(std::min<std::size_t>(n, 4096));
      for (std::size_t i = 0; i < n; ++i) {
        accept(",");
        const TokenRef tex = next();
        if (!(tex->kind == TokenKind::identifier && tex->text == "texture")) error_expected("'texture'", tex);
        Texture entry = default_texture();
        parse_texture_body(entry);
        textures.push_back(std::move(entry));
      }
      accept(",");
      expect("}", item);
    } else if (item == "face_indices") {
      // After a face and a comma: a texture index, or the next face — a vector literal or
      // a vector identifier (shapes.inc's HF macros write `F1+A, F2+A`).
      const auto texture_index_follows = [&] {
        const TokenRef t = peek();
        if (!starts_expression(t) || t->is_symbol("<")) return false;
        if (t->kind != TokenKind::identifier) return true;
        const auto value = symbols_.find(t->text);
        const auto* n = value ? std::get_if<Numeric>(value.get()) : nullptr;
        return !n || n->is_scalar();
      };
      next();
      expect("{", item);
      const std::size_t n = count_of("face_indices");
      data->indices.reserve(3 * n);
      const std::size_t vertices = data->vertex_count();
      std::size_t i = 0;
      for (; i < n && !peek()->is_symbol("}"); ++i) {
        accept(",");
        const auto f = index_vector("a mesh2 face index", vertices);
        data->indices.insert(data->indices.end(), f.begin(), f.end());
        // One texture index (the face's texture) or three (a texture per vertex, blended
        // across the face) may follow, into texture_list.
        std::uint32_t slots[3];
        int given = 0;
        for (int k = 0; k < 3 && accept(","); ++k) {
          if (!texture_index_follows()) break;
          const Where at = peek().where();
          const double x = parse_float("a mesh2 texture index");
          if (!(x >= 0) || x != std::floor(x) || x >= static_cast<double>(textures.size()))
            error(at, textures.empty() ? std::string("a mesh2 texture index needs a texture_list before face_indices")
                                       : fmt::format("a mesh2 texture index {} is out of range (0 to {})", x,
                                                     textures.size() - 1));
          slots[given++] = static_cast<std::uint32_t>(x);
        }
        if (given == 2) error(peek().where(), "a mesh2 face takes one texture index or three, not two");
        if (given > 0 && !any_face_texture) {
          // The faces before this one have none: the object's texture.
          any_face_texture = true;
          data->texture_indices.assign(data->indices.size() - 3, MeshData::own_texture);
        }
        if (any_face_texture) {
          if (given == 0) slots[0] = MeshData::own_texture;
          if (given < 3) slots[1] = slots[2] = slots[0];
          data->texture_indices.insert(data->texture_indices.end(), slots, slots + 3);
        }
      }
      accept(",");
      close_block("face_indices", n, i);
      have_faces = true;
    } else if (item == "normal_indices") {
      next();
      expect("{", item);
      const std::size_t n = count_of("normal_indices");
      data->normal_indices.reserve(3 * n);
      std::size_t i = 0;
      for (; i < n && !peek()->is_symbol("}"); ++i) {
        accept(",");
        const auto f = index_vector("a mesh2 normal index", normal_count);
        data->normal_indices.insert(data->normal_indices.end(), f.begin(), f.end());
      }
      accept(",");
      close_block("normal_indices", n, i);
      have_normal_indices = true;
    } else if (item == "inside_vector") {
      next();
      data->inside_vector = parse_vector("inside_vector");
    } else {
      break;
    }
  }
  if (data->vertex_count() == 0) error(keyword.where(), "a mesh2 needs vertex_vectors");
  if (!have_faces || data->indices.empty()) error(keyword.where(), "a mesh2 needs face_indices");
  if (have_normal_indices && data->normal_indices.size() != data->indices.size())
    error(keyword.where(), "a mesh2 needs as many normal_indices as face_indices");
  if (have_uv_indices && data->uv_indices.size() != data->indices.size())
    error(keyword.where(), "a mesh2 needs as many uv_indices as face_indices");
  if (!have_uv_indices && uv_count > 0) {
    // As for normals: without uv_indices, the face indices pick the uv vectors.
    if (uv_count != data->vertex_count())
      error(keyword.where(), "mesh2 uv_vectors without uv_indices need one uv vector per vertex");
    data->uv_indices = data->indices;
  }
  if (!have_normal_indices && normal_count > 0) {
    // As POV-Ray: without normal_indices, the face indices pick the normals too.
    if (normal_count != data->vertex_count())
      error(keyword.where(), "mesh2 normal_vectors without normal_indices need one normal per vertex");
    data->normal_indices = data->indices;
  }
  data->texture_count = static_cast<std::uint32_t>(textures.size());
  MeshDesc mesh = finish_mesh(std::move(data), keyword.where());
  if (any_face_texture) mesh.textures = std::make_shared<const std::vector<Texture>>(std::move(textures));
  return mesh;
}

// obj_mesh { "file.obj" [inside_vector <v>] modifiers }: a Wavefront OBJ file's faces
// (polygons are split into fans by tinyobjloader), with its vertex normals when it has them.
// Materials (.mtl) are not read; the object's own texture applies.
MeshDesc Parser::parse_obj_mesh_body(TokenRef keyword) {
  const Where at = peek().where();
  const std::string name = parse_string("the OBJ file name");
  const std::filesystem::path path = find_file(name);
  if (path.empty()) error(at, fmt::format("cannot find the OBJ file \"{}\"", name));
  if (!may_read(path))
    error(at, fmt::format("reading '{}' is not allowed: a scene reads files only in its own folder, the library "
                          "paths and the standard include folder (--allow-path DIR permits another folder)",
                          path.string()));
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = "/nonexistent";  // materials are not read
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path.string(), config))
    error(at, fmt::format("cannot read the OBJ file '{}': {}", path.string(), reader.Error()));
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  auto data = std::make_shared<MeshData>();
  data->vertices.reserve(attrib.vertices.size() + 1);
  for (std::size_t i = 0; i + 2 < attrib.vertices.size(); i += 3)
    data->add_vertex({attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]});
  data->normals.assign(attrib.normals.begin(), attrib.normals.end());
  bool any_normal = false;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& idx = shape.mesh.indices;
    std::size_t offset = 0;
    for (unsigned char fv : shape.mesh.num_face_vertices) {
      if (fv == 3) {
        bool smooth = true;
        for (int k = 0; k < 3; ++k) {
          const tinyobj::index_t& v = idx[offset + k];
          if (v.vertex_index < 0) error(at, fmt::format("'{}': a face without a vertex index", path.string()));
          data->indices.push_back(static_cast<std::uint32_t>(v.vertex_index));
          smooth = smooth && v.normal_index >= 0;
        }
        for (int k = 0; k < 3; ++k)
          data->normal_indices.push_back(smooth ? static_cast<std::uint32_t>(idx[offset + k].normal_index)
                                                : MeshData::flat);
        any_normal = any_normal || smooth;
      }
      offset += fv;
    }
  }
  if (!any_normal) data->normal_indices.clear();
  if (!reader.Warning().empty())
    warn_once("obj warning", at, fmt::format("'{}': {}", path.string(), reader.Warning()));
  if (data->indices.empty()) error(at, fmt::format("the OBJ file '{}' has no faces", path.string()));
  while (peek()->kind == TokenKind::identifier && peek()->text == "inside_vector") {
    next();
    data->inside_vector = parse_vector("inside_vector");
  }
  return finish_mesh(std::move(data), keyword.where());
}

}  // namespace solidray
