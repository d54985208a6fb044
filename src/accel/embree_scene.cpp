#include "accel/embree_scene.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "core/float_rounding.hpp"
#include "geometry/mesh.hpp"
#include "geometry/plane.hpp"

namespace solidray {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// What the user geometry's callbacks read through Embree's user pointer.
struct UserShapes {
  std::vector<const Shape*> shapes;
  // Added around every box: covers the float rounding of the ray Embree traverses with,
  // a few ulps of the scene's magnitude (see EmbreeScene::Impl::float_ray).
  double pad = 0;
};

// Extends Embree's context with our double-precision query. Embree hands the context
// pointer back to every callback, so the callbacks read the exact ray from here rather
// than the float copy Embree traverses with. Standard layout: `rtc` must come first.
struct QueryContext {
  RTCIntersectContext rtc;
  const Ray* ray;
  double t_min;
  double t_max;     // shrinks to the nearest hit found so far
  double t_offset;  // Embree's float ray starts at ray->at(t_offset), see float_ray()
  const std::vector<const Mesh*>* instances;  // by top-level geometry id: the mesh an instance shows
  std::optional<Hit> best;
  bool transmitting_only = false;  // closest hit among transmitting shadow casters only
  bool occluded = false;
  const Shape* blocker = nullptr;  // occluded by this user shape (null: by a native mesh)
  bool failed = false;
};

// The context of a packet query (closest_hits): up to eight exact rays, each with its own
// interval and nearest hit so far. The callbacks tell it from QueryContext by the packet
// size Embree passes them: Embree 3 calls back with the size and lane order of the query
// (rtcIntersect8 → N = 8, rtcIntersect1 → N = 1).
struct PacketContext {
  static constexpr unsigned size = EmbreeScene::packet_size;
  RTCIntersectContext rtc;
  const Ray* rays;
  std::optional<Hit>* best;  // one per lane, in and out
  double t_min[size];
  double t_max[size];  // each shrinks to its lane's nearest hit
  double t_offset[size];
  bool failed = false;
};

void bounds_callback(const RTCBoundsFunctionArguments* args) {
  const auto* user = static_cast<const UserShapes*>(args->geometryUserPtr);
  Bounds3 b = user->shapes[args->primID]->bounds();
  b.lo -= Vec3(user->pad);
  b.hi += Vec3(user->pad);
  RTCBounds* out = args->bounds_o;
  out->lower_x = float_below(b.lo.x);
  out->lower_y = float_below(b.lo.y);
  out->lower_z = float_below(b.lo.z);
  out->upper_x = float_above(b.hi.x);
  out->upper_y = float_above(b.hi.y);
  out->upper_z = float_above(b.hi.z);
}

// A user primitive against the lanes of a packet query.
void intersect_packet(const RTCIntersectFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<PacketContext*>(args->context);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  try {
    const Shape* shape = static_cast<const UserShapes*>(args->geometryUserPtr)->shapes[args->primID];
    for (unsigned i = 0; i < args->N; ++i) {
      if (!args->valid[i]) continue;
      if (auto hit = intersect_within_reach(*shape, ctx->rays[i], ctx->t_min[i], ctx->t_max[i])) {
        ctx->best[i] = hit;
        ctx->t_max[i] = hit->t;
        RTCRayN_tfar(rays, args->N, i) = float_above(hit->t - ctx->t_offset[i]);
        RTCHitN_geomID(hits, args->N, i) = args->geomID;
        RTCHitN_primID(hits, args->N, i) = args->primID;
      }
    }
  } catch (...) {
    ctx->failed = true;  // no exception may cross into Embree
  }
}

void intersect_callback(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1) return intersect_packet(args);
  if (!args->valid[0]) return;
  auto* ctx = reinterpret_cast<QueryContext*>(args->context);
  try {
    const Shape* shape = static_cast<const UserShapes*>(args->geometryUserPtr)->shapes[args->primID];
    if (ctx->transmitting_only && !(shape->attributes.casts_shadow && shape->attributes.transmits_light)) return;
    if (auto hit = intersect_within_reach(*shape, *ctx->ray, ctx->t_min, ctx->t_max)) {
      ctx->best = hit;
      ctx->t_max = hit->t;
      RTCRayN_tfar(RTCRayHitN_RayN(args->rayhit, args->N), args->N, 0) = float_above(hit->t - ctx->t_offset);
      RTCHitN_geomID(RTCRayHitN_HitN(args->rayhit, args->N), args->N, 0) = args->geomID;
      RTCHitN_primID(RTCRayHitN_HitN(args->rayhit, args->N), args->N, 0) = args->primID;
    }
  } catch (...) {
    ctx->failed = true;  // no exception may cross into Embree
  }
}

// The context of a packet occlusion query (occluded_lanes), told from QueryContext by the
// packet size as PacketContext is.
struct PacketOcclusionContext {
  RTCIntersectContext rtc;
  const Ray* rays;
  const double* t_min;  // one interval per lane
  const double* t_max;
  std::uint32_t blocked = 0;  // bit i: lane i is blocked
  const Shape* blocker = nullptr;
  bool failed = false;
};

void occluded_packet(const RTCOccludedFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<PacketOcclusionContext*>(args->context);
  try {
    const Shape* shape = static_cast<const UserShapes*>(args->geometryUserPtr)->shapes[args->primID];
    if (!shape->attributes.casts_shadow || shape->attributes.transmits_light) return;
    for (unsigned i = 0; i < args->N; ++i) {
      if (!args->valid[i] || (ctx->blocked >> i & 1u)) continue;
      if (intersect_within_reach(*shape, ctx->rays[i], ctx->t_min[i], ctx->t_max[i])) {
        ctx->blocked |= 1u << i;
        ctx->blocker = shape;
        RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
      }
    }
  } catch (...) {
    ctx->failed = true;
  }
}

void occluded_callback(const RTCOccludedFunctionNArguments* args) {
  if (args->N != 1) return occluded_packet(args);
  if (!args->valid[0]) return;
  auto* ctx = reinterpret_cast<QueryContext*>(args->context);
  try {
    const Shape* shape = static_cast<const UserShapes*>(args->geometryUserPtr)->shapes[args->primID];
    if (shape->attributes.casts_shadow && !shape->attributes.transmits_light &&
        intersect_within_reach(*shape, *ctx->ray, ctx->t_min, ctx->t_max)) {
      ctx->occluded = true;
      ctx->blocker = shape;
      RTCRayN_tfar(args->ray, args->N, 0) = -std::numeric_limits<float>::infinity();
    }
  } catch (...) {
    ctx->failed = true;
  }
}

// Native triangles: Embree finds the candidate triangle with its float ray; this filter
// recomputes t exactly (double Möller–Trumbore on the same float vertices, in the mesh's
// object space, against the double ray) and accepts the hit only when that t lies in the
// query's exact interval, so t means the same as on the user-geometry path.
const Mesh* filtered_mesh(const QueryContext* ctx, RTCHitN* hit, unsigned N, unsigned i) {
  const unsigned inst = RTCHitN_instID(hit, N, i, 0);
  return inst < ctx->instances->size() ? (*ctx->instances)[inst] : nullptr;
}

void mesh_intersect_filter(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<QueryContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    try {
      const Mesh* mesh = filtered_mesh(ctx, args->hit, args->N, i);
      const auto& a = mesh ? mesh->attributes : ObjectAttributes{};
      if (!mesh || (ctx->transmitting_only && !(a.casts_shadow && a.transmits_light))) {
        args->valid[i] = 0;
        continue;
      }
      const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
      const auto t = mesh->triangle_t(*ctx->ray, prim, ctx->t_min, ctx->t_max, true);
      if (!t || beyond_reach(mesh->reach_squared, *ctx->ray, *t)) {
        args->valid[i] = 0;
        continue;
      }
      ctx->best = Hit{*t, mesh, static_cast<std::int32_t>(prim), false};
      ctx->t_max = *t;
    } catch (...) {
      ctx->failed = true;
      args->valid[i] = 0;
    }
  }
}

void mesh_occluded_filter(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<QueryContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    try {
      const Mesh* mesh = filtered_mesh(ctx, args->hit, args->N, i);
      const auto t = mesh && mesh->attributes.casts_shadow && !mesh->attributes.transmits_light
                         ? mesh->triangle_t(*ctx->ray, RTCHitN_primID(args->hit, args->N, i), ctx->t_min, ctx->t_max, true)
                         : std::nullopt;
      if (!t || beyond_reach(mesh->reach_squared, *ctx->ray, *t)) {
        args->valid[i] = 0;
        continue;
      }
      ctx->occluded = true;
    } catch (...) {
      ctx->failed = true;
      args->valid[i] = 0;
    }
  }
}

// An unbounded shape, with the same pointer as a Plane when it is one (a scene's floor, met
// by nearly every ray): Plane::crossing is its intersect(), inline and without a virtual call.
struct UnboundedShape {
  const Shape* shape;
  const Plane* plane;  // null if the shape is no plane
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const {
    if (!plane) return intersect_within_reach(*shape, ray, t_min, t_max);
    auto hit = plane->crossing(ray, t_min, t_max);
    if (hit && beyond_reach(plane->reach_squared, ray, hit->t)) return std::nullopt;
    return hit;
  }
};

void error_callback(void* user, RTCError code, const char* message) {
  auto* last_error = static_cast<std::string*>(user);
  *last_error = "Embree error " + std::to_string(static_cast<int>(code)) + ": " + (message ? message : "");
}

}  // namespace

struct EmbreeScene::Impl {
  UserShapes bounded;
  // Bounded shapes hidden from some rays (no_image, no_reflection): one user geometry each
  // for hidden_from = 1, 2, 3, whose Embree geometry mask leaves out those rays' bits, so
  // scenes without such objects traverse exactly as before.
  std::array<UserShapes, 3> hidden;
  bool has_bounded() const {
    return !bounded.shapes.empty() || !hidden[0].shapes.empty() || !hidden[1].shapes.empty() ||
           !hidden[2].shapes.empty();
  }
  std::vector<UnboundedShape> unbounded;
  std::vector<const Mesh*> meshes;     // drawn as native Embree triangles
  std::vector<const Mesh*> instances;  // by top-level geometry id (null for the user geometry)
  std::unordered_map<const MeshData*, RTCScene> mesh_scenes;  // one Embree scene per shared buffer
  Bounds3 finite_bounds;
  std::string last_error;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  QueryRecorder* recorder = nullptr;  // almost always null: one predictable test per query
  // Rays float_ray refused (EmbreeScene::untraceable_rays); touched only for such rays.
  mutable std::atomic<std::uint64_t> untraceable{0};

  std::optional<Hit> closest_hit(const Ray& ray, double t_min, double t_max, HitFilter filter,
                                 std::uint32_t seen_by) const;
  // occluded() past the hint and the unbounded shapes: Embree's single-ray traversal.
  bool embree_occluded(const Ray& ray, double t_min, double t_max, const Shape*& blocker) const;

  // Embree traverses a float copy of the ray. To keep its rounding error relative to the
  // scene's own size (not to a far-away eye), the float ray starts where the double ray
  // enters the scene's bounding box: origin ray.at(t_offset), parameters shifted by t_offset.
  bool float_ray(const Ray& ray, double t_min, double t_max, RTCRay& out, double& t_offset) const {
    if (finite_bounds.contains(ray.origin)) {
      // Most rays start inside the box; their float ray starts at the exact origin (shadow
      // rays, whose t_min is a small margin, too: no clip needed).
      t_offset = 0;
    } else {
      double t0 = t_min, t1 = t_max;
      if (!finite_bounds.clip(ray, t0, t1)) return false;
      t_offset = t0 > 0 ? t0 : 0;
    }
    const Vec3 o = ray.at(t_offset);
    out.org_x = static_cast<float>(o.x);
    out.org_y = static_cast<float>(o.y);
    out.org_z = static_cast<float>(o.z);
    out.dir_x = static_cast<float>(ray.direction.x);
    out.dir_y = static_cast<float>(ray.direction.y);
    out.dir_z = static_cast<float>(ray.direction.z);
    out.tnear = std::max(0.0f, float_below(t_min - t_offset));
    out.tfar = float_above(t_max - t_offset);
    out.time = 0;
    out.mask = 0xFFFFFFFFu;
    out.id = 0;
    out.flags = 0;
    if (!embree_can_trace(out)) [[unlikely]] {
      untraceable.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    return true;
  }

  // Embree's own test of a ray it is given (RayK::valid(), which Debian's build asserts on
  // every query, aborting the process): every coordinate of origin and direction within
  // ±FLT_LARGE = 1.844·10¹⁸, and tnear and tfar numbers. A degenerate camera (`right` of zero
  // length with an `angle`, `right x*1e300`) or coordinates of 10¹⁸ and more make rays that
  // fail it; they are taken to miss every bounded shape. Tested a little more strictly, in
  // one comparison: the magnitudes' sum within FLT_LARGE (a NaN or an infinity anywhere
  // fails it; so does a ray whose coordinates are each near 10¹⁸, which no scene has). tnear
  // is never NaN (float_ray's max with 0 returns 0 then); tfar ≥ 0 fails for NaN.
  static bool embree_can_trace(const RTCRay& r) {
    constexpr float large = 1.844e18f;
    const float sum = std::abs(r.org_x) + std::abs(r.org_y) + std::abs(r.org_z) + std::abs(r.dir_x) +
                      std::abs(r.dir_y) + std::abs(r.dir_z);
    return sum <= large && r.tfar >= 0.0f;
  }
};

EmbreeScene::EmbreeScene(std::vector<const Shape*> shapes) : impl_(std::make_unique<Impl>()) {
  for (const Shape* s : shapes) {
    const Bounds3 b = s->bounds();
    if (b.empty()) continue;  // nothing to hit (an intersection of disjoint solids)
    const auto* mesh = dynamic_cast<const Mesh*>(s);
    if (mesh && b.is_finite() && mesh->data()->triangle_count() > 0) {
      impl_->meshes.push_back(mesh);
      impl_->finite_bounds.grow(b);
    } else if (b.is_finite()) {
      const unsigned hidden = s->attributes.hidden_from & 3u;
      (hidden ? impl_->hidden[hidden - 1] : impl_->bounded).shapes.push_back(s);
      impl_->finite_bounds.grow(b);
    } else {
      impl_->unbounded.push_back({s, dynamic_cast<const Plane*>(s)});
    }
  }
  // Pad the scene box: Embree's float boxes are rounded outward, and the float ray may sit
  // a few ulps of the scene's magnitude away from the exact one.
  if (!impl_->finite_bounds.empty()) {
    const Bounds3& b = impl_->finite_bounds;
    const double magnitude = std::max(max_component(abs(b.lo)), max_component(abs(b.hi)));
    impl_->bounded.pad = 1e-6 * magnitude + 1e-9;
    for (UserShapes& h : impl_->hidden) h.pad = impl_->bounded.pad;
    impl_->finite_bounds = Bounds3{b.lo - Vec3(2 * impl_->bounded.pad), b.hi + Vec3(2 * impl_->bounded.pad)};
  }

  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error("cannot create the Embree device");
  rtcSetDeviceErrorFunction(impl_->device, error_callback, &impl_->last_error);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  auto add_user_geometry = [&](UserShapes& user, unsigned hidden_from) {
    if (user.shapes.empty()) return;
    RTCGeometry geometry = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(user.shapes.size()));
    rtcSetGeometryUserData(geometry, &user);
    rtcSetGeometryBoundsFunction(geometry, bounds_callback, &user);
    rtcSetGeometryIntersectFunction(geometry, intersect_callback);
    rtcSetGeometryOccludedFunction(geometry, occluded_callback);
    rtcSetGeometryMask(geometry, ~hidden_from);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl_->scene, geometry);
    rtcReleaseGeometry(geometry);
  };
  add_user_geometry(impl_->bounded, 0);
  for (unsigned k = 0; k < 3; ++k) add_user_geometry(impl_->hidden[k], k + 1);
  for (const Mesh* mesh : impl_->meshes) {
    // A mesh buffer used by several objects is one Embree scene, instanced by each object.
    const MeshData& data = *mesh->data();
    RTCScene& mesh_scene = impl_->mesh_scenes[&data];
    if (!mesh_scene) {
      mesh_scene = rtcNewScene(impl_->device);
      rtcSetSceneFlags(mesh_scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_COMPACT);
      rtcSetSceneBuildQuality(mesh_scene, RTC_BUILD_QUALITY_MEDIUM);
      RTCGeometry triangles = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
      // Our own buffers, not copies (the vertex buffer ends with the padding float Embree needs).
      rtcSetSharedGeometryBuffer(triangles, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, data.vertices.data(), 0,
                                 3 * sizeof(float), data.vertex_count());
      rtcSetSharedGeometryBuffer(triangles, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, data.indices.data(), 0,
                                 3 * sizeof(std::uint32_t), data.triangle_count());
      rtcSetGeometryIntersectFilterFunction(triangles, mesh_intersect_filter);
      rtcSetGeometryOccludedFilterFunction(triangles, mesh_occluded_filter);
      rtcCommitGeometry(triangles);
      rtcAttachGeometry(mesh_scene, triangles);
      rtcReleaseGeometry(triangles);
      rtcCommitScene(mesh_scene);
    }
    RTCGeometry instance = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(instance, mesh_scene);
    rtcSetGeometryTimeStepCount(instance, 1);
    const Matrix4& m = mesh->world_from_object().matrix();
    float xfm[12];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) xfm[3 * c + r] = static_cast<float>(m.m[r][c]);
    rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcSetGeometryMask(instance, ~(mesh->attributes.hidden_from & 3u));
    rtcCommitGeometry(instance);
    const unsigned id = rtcAttachGeometry(impl_->scene, instance);
    rtcReleaseGeometry(instance);
    if (impl_->instances.size() <= id) impl_->instances.resize(id + 1, nullptr);
    impl_->instances[id] = mesh;
  }
  rtcCommitScene(impl_->scene);
  if (!impl_->last_error.empty()) throw std::runtime_error(impl_->last_error);
}

EmbreeScene::~EmbreeScene() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  for (auto& [data, mesh_scene] : impl_->mesh_scenes) rtcReleaseScene(mesh_scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

const Bounds3& EmbreeScene::finite_bounds() const { return impl_->finite_bounds; }
std::size_t EmbreeScene::native_mesh_count() const { return impl_->mesh_scenes.size(); }
std::size_t EmbreeScene::native_instance_count() const { return impl_->meshes.size(); }
std::uint64_t EmbreeScene::untraceable_rays() const { return impl_->untraceable.load(std::memory_order_relaxed); }

double EmbreeScene::next_t_min(const Ray& ray, double t) {
  // The root solvers place a hit within a few ulps of the hit point's magnitude; step a
  // million times that (as offset_from_surface does), measured along this ray.
  const Vec3 p = ray.at(t);
  const double scale = std::max(1.0, max_component(abs(p)));
  const double len = length(ray.direction);
  return t + (len > 0 ? 1e-9 * scale / len : 0.0);
}

void EmbreeScene::record_queries(QueryRecorder* recorder) { impl_->recorder = recorder; }

std::optional<Hit> EmbreeScene::closest_hit(const Ray& ray, double t_min, double t_max, HitFilter filter,
                                            std::uint32_t seen_by) const {
  if (impl_->recorder) [[unlikely]]
    impl_->recorder->record({ray, t_min, t_max,
                             filter == HitFilter::all ? RecordedQuery::Kind::closest
                                                      : RecordedQuery::Kind::closest_transmitting});
  return impl_->closest_hit(ray, t_min, t_max, filter, seen_by);
}

bool EmbreeScene::occluded(const Ray& ray, double t_min, double t_max) const {
  const Shape* blocker = nullptr;
  return occluded(ray, t_min, t_max, blocker);
}

bool EmbreeScene::occluded(const Ray& ray, double t_min, double t_max, const Shape*& blocker) const {
  const Impl& impl = *impl_;
  if (impl.recorder) [[unlikely]]
    impl.recorder->record({ray, t_min, t_max, RecordedQuery::Kind::occluded});
  // The same test the callbacks make, on one shape.
  if (blocker && blocker->attributes.casts_shadow && !blocker->attributes.transmits_light &&
      intersect_within_reach(*blocker, ray, t_min, t_max))
    return true;
  blocker = nullptr;
  for (const UnboundedShape& u : impl.unbounded)
    if (u.shape->attributes.casts_shadow && !u.shape->attributes.transmits_light &&
        u.intersect(ray, t_min, t_max)) {
      blocker = u.shape;
      return true;
    }
  if (!impl.has_bounded() && impl.meshes.empty()) return false;
  return impl.embree_occluded(ray, t_min, t_max, blocker);
}

bool EmbreeScene::Impl::embree_occluded(const Ray& ray, double t_min, double t_max, const Shape*& blocker) const {
  // The float ray first: most rays that miss the scene box stop here.
  RTCRay embree_ray;
  double t_offset;
  if (!float_ray(ray, t_min, t_max, embree_ray, t_offset)) return false;
  QueryContext ctx;
  rtcInitIntersectContext(&ctx.rtc);
  ctx.ray = &ray;
  ctx.t_min = t_min;
  ctx.t_max = t_max;
  ctx.t_offset = t_offset;
  ctx.instances = &instances;
  rtcOccluded1(scene, &ctx.rtc, &embree_ray);
  if (ctx.failed) throw std::runtime_error("a shape failed during an occlusion test");
  blocker = ctx.blocker;
  return ctx.occluded;
}

std::uint32_t EmbreeScene::occluded_lanes(std::span<const Ray> rays, std::uint32_t lanes, std::span<const double> t_min,
                                          std::span<const double> t_max, const Shape*& blocker) const {
  const Impl& impl = *impl_;
  const std::size_t n = std::min({rays.size(), t_min.size(), t_max.size(), packet_size});
  if (impl.recorder) [[unlikely]]
    for (std::size_t i = 0; i < n; ++i)
      if (lanes >> i & 1u)
        impl.recorder->record({rays[i], t_min[i], t_max[i], RecordedQuery::Kind::occluded_lane, std::uint8_t(i),
                               !(lanes & ((1u << i) - 1))});
  // As occluded(): the hint, then the unbounded shapes, lane by lane; what they leave open
  // goes to Embree. The hint passes from lane to lane as from one single-ray query to the
  // next: kept while it blocks, dropped (or replaced by an unbounded blocker) when it does not.
  std::uint32_t blocked = 0, open = 0;
  const Shape* hint =
      blocker && blocker->attributes.casts_shadow && !blocker->attributes.transmits_light ? blocker : nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(lanes >> i & 1u)) continue;
    if (hint && intersect_within_reach(*hint, rays[i], t_min[i], t_max[i])) {
      blocked |= 1u << i;
      continue;
    }
    hint = nullptr;
    for (const UnboundedShape& u : impl.unbounded)
      if (u.shape->attributes.casts_shadow && !u.shape->attributes.transmits_light &&
          u.intersect(rays[i], t_min[i], t_max[i])) {
        blocked |= 1u << i;
        hint = u.shape;
        break;
      }
    if (!(blocked >> i & 1u)) open |= 1u << i;
  }
  blocker = hint;
  if (!open || (!impl.has_bounded() && impl.meshes.empty())) return blocked;
  if (!impl.meshes.empty() || !(open & (open - 1))) {  // (one open lane)
    // Native meshes filter per single ray (as closest_hits); a lone lane is one ray.
    for (std::size_t i = 0; i < n; ++i) {
      if (!(open >> i & 1u)) continue;
      const Shape* found = nullptr;
      if (impl.embree_occluded(rays[i], t_min[i], t_max[i], found)) {
        blocked |= 1u << i;
        blocker = found;
      }
    }
    return blocked;
  }
  PacketOcclusionContext ctx;
  rtcInitIntersectContext(&ctx.rtc);
  ctx.rtc.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  ctx.rays = rays.data();
  ctx.t_min = t_min.data();
  ctx.t_max = t_max.data();
  alignas(32) int valid[packet_size] = {};
  RTCRay8 packet;
  bool any = false;
  for (std::size_t i = 0; i < packet_size; ++i) {
    if (!(open >> i & 1u)) continue;
    RTCRay one;
    double t_offset;  // the callbacks test the exact ray: the offset only places the float one
    if (!impl.float_ray(rays[i], t_min[i], t_max[i], one, t_offset)) continue;
    packet.org_x[i] = one.org_x;
    packet.org_y[i] = one.org_y;
    packet.org_z[i] = one.org_z;
    packet.dir_x[i] = one.dir_x;
    packet.dir_y[i] = one.dir_y;
    packet.dir_z[i] = one.dir_z;
    packet.tnear[i] = one.tnear;
    packet.tfar[i] = one.tfar;
    packet.time[i] = 0;
    packet.mask[i] = 0xFFFFFFFFu;
    packet.id[i] = static_cast<unsigned>(i);
    packet.flags[i] = 0;
    valid[i] = -1;
    any = true;
  }
  if (!any) return blocked;
  rtcOccluded8(valid, impl.scene, &ctx.rtc, &packet);
  if (ctx.failed) throw std::runtime_error("a shape failed during an occlusion test");
  if (ctx.blocked) blocker = ctx.blocker;
  return blocked | ctx.blocked;
}

std::optional<Hit> EmbreeScene::Impl::closest_hit(const Ray& ray, double t_min, double t_max, HitFilter filter,
                                                  std::uint32_t seen_by) const {
  std::optional<Hit> best;
  const bool transmitting_only = filter == HitFilter::transmitting_shadow_casters;
  // Unbounded shapes first: their hit, if any, narrows the interval Embree searches.
  for (const UnboundedShape& u : unbounded) {
    const Shape* s = u.shape;
    if (transmitting_only && !(s->attributes.casts_shadow && s->attributes.transmits_light)) continue;
    if (s->attributes.hidden_from & seen_by) continue;
    if (auto hit = u.intersect(ray, t_min, t_max)) {
      best = hit;
      t_max = hit->t;
    }
  }
  if (!has_bounded() && meshes.empty()) return best;

  QueryContext ctx;
  rtcInitIntersectContext(&ctx.rtc);
  ctx.ray = &ray;
  ctx.t_min = t_min;
  ctx.t_max = t_max;
  ctx.instances = &instances;
  ctx.transmitting_only = transmitting_only;
  RTCRayHit rayhit;
  if (!float_ray(ray, t_min, t_max, rayhit.ray, ctx.t_offset)) return best;
  rayhit.ray.mask = seen_by;  // the geometries of hidden shapes leave out its bit
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &ctx.rtc, &rayhit);
  if (ctx.failed) throw std::runtime_error("a shape failed during intersection");
  return ctx.best ? ctx.best : best;
}

void EmbreeScene::closest_hits(std::span<const Ray> rays, double t_min, std::span<std::optional<Hit>> hits,
                               std::uint32_t seen_by) const {
  const std::size_t n = std::min(rays.size(), hits.size());
  if (n > packet_size) throw std::invalid_argument("closest_hits: more rays than a packet holds");
  // Native meshes filter their hits per single ray (mesh_intersect_filter); scenes with
  // meshes, and a lone ray, take the single-ray query.
  if (impl_->recorder) [[unlikely]]
    for (std::size_t i = 0; i < n; ++i)
      impl_->recorder->record({rays[i], t_min, infinity, RecordedQuery::Kind::packet_lane, std::uint8_t(i)});
  if (!impl_->meshes.empty() || n == 1) {
    for (std::size_t i = 0; i < n; ++i) hits[i] = impl_->closest_hit(rays[i], t_min, infinity, HitFilter::all, seen_by);
    return;
  }
  PacketContext ctx;
  rtcInitIntersectContext(&ctx.rtc);
  ctx.rtc.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  ctx.rays = rays.data();
  ctx.best = hits.data();
  alignas(32) int valid[packet_size] = {};
  RTCRayHit8 packet;
  bool any = false;
  for (std::size_t i = 0; i < packet_size; ++i) {
    packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
    if (i >= n) continue;
    double t_max = infinity;
    // As closest_hit: the unbounded shapes first, their hit narrowing the lane's interval.
    // (The nearest is kept in a local Hit and stored once: assigning each optional<Hit> went
    // through the stack in pieces and was read back whole, a stalled store-to-load
    // forwarding of ~8% of a plane pixel's traversal.)
    Hit nearest;
    bool found = false;
    for (const UnboundedShape& u : impl_->unbounded)
      if (!(u.shape->attributes.hidden_from & seen_by))
        if (auto hit = u.intersect(rays[i], t_min, t_max)) {
          nearest = *hit;
          found = true;
          t_max = hit->t;
        }
    if (found)
      hits[i].emplace(nearest);
    else
      hits[i].reset();
    ctx.t_min[i] = t_min;
    ctx.t_max[i] = t_max;
    RTCRay one;
    if (!impl_->has_bounded() || !impl_->float_ray(rays[i], t_min, t_max, one, ctx.t_offset[i])) continue;
    packet.ray.org_x[i] = one.org_x;
    packet.ray.org_y[i] = one.org_y;
    packet.ray.org_z[i] = one.org_z;
    packet.ray.dir_x[i] = one.dir_x;
    packet.ray.dir_y[i] = one.dir_y;
    packet.ray.dir_z[i] = one.dir_z;
    packet.ray.tnear[i] = one.tnear;
    packet.ray.tfar[i] = one.tfar;
    packet.ray.time[i] = 0;
    packet.ray.mask[i] = seen_by;
    packet.ray.id[i] = static_cast<unsigned>(i);
    packet.ray.flags[i] = 0;
    valid[i] = -1;
    any = true;
  }
  if (!any) return;
  rtcIntersect8(valid, impl_->scene, &ctx.rtc, &packet);
  if (ctx.failed) throw std::runtime_error("a shape failed during intersection");
}

}  // namespace solidray
