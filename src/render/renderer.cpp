#include "render/renderer.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <cmath>
#include <cstdint>
#include <vector>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "core/mix64.hpp"
#include "render/photon_shooting.hpp"
#include "render/radiosity_pretrace.hpp"
#include "render/shading.hpp"

namespace solidray {

namespace {
constexpr int tile_size = 16;

// A number in [−0.5, 0.5) that depends only on the pixel and the sample (and which of the
// two axes): sub-pixel jitter that is the same for any thread count or tile order.
double jitter_of(int x, int y, int sample, int axis) {
  const std::uint64_t key = (std::uint64_t(std::uint32_t(x)) << 32) ^ std::uint64_t(std::uint32_t(y));
  const std::uint64_t h = mix64(mix64(key) ^ (std::uint64_t(sample) << 1 | std::uint64_t(axis)));
  return static_cast<double>(h >> 11) * 0x1.0p-53 - 0.5;
}

// What each render thread keeps: its ray counts and its shadow hints (shading.hpp).
struct ThreadState {
  RayCounters counters;
  ShadowHints hints;
};

// The pixels of one row of tiles, its rows [y0, y0 + tile_size) clipped to the image, one
// after the other: where that row's tiles write.
struct TileRow {
  Color* pixels;
  int width;
  int y0;
  double* background_shares = nullptr;  // with alpha output: the rows' Film::background_share
  Color& at(int x, int y) const { return pixels[std::size_t(y - y0) * width + x]; }
  // Where the pixel's background share goes, or null without alpha output.
  double* share_at(int x, int y) const {
    return background_shares ? background_shares + std::size_t(y - y0) * width + x : nullptr;
  }
};

// Where each row of tiles is rendered: its rows of the film, or, when no film is kept, a
// buffer from a pool, taken by the first of the row's tiles to start and given back once
// rows_done has had the finished row. Rows of tiles finish about in the order they start,
// so the pool stays at a few buffers a thread, reused (their pages faulted in once).
class TileRowStore {
 public:
  TileRowStore(Film* film, int width, int tiles_y)
      : film_(film), width_(width), in_use_(film ? 0 : std::size_t(tiles_y), nullptr) {}

  TileRow take(int ty) {
    const int y0 = ty * tile_size;
    if (film_)
      return {film_->pixels.data() + std::size_t(y0) * std::size_t(width_), width_, y0,
              film_->background_share.empty() ? nullptr
                                              : film_->background_share.data() + std::size_t(y0) * std::size_t(width_)};
    std::lock_guard lock(mutex_);
    Color*& buffer = in_use_[std::size_t(ty)];
    if (!buffer) {
      if (free_.empty()) {
        owned_.push_back(std::make_unique<Color[]>(std::size_t(width_) * tile_size));
        free_.push_back(owned_.back().get());
      }
      buffer = free_.back();
      free_.pop_back();
    }
    return {buffer, width_, y0};
  }

  // After the row's last tile and rows_done: its buffer is free for another row.
  void give_back(int ty) {
    if (film_) return;
    std::lock_guard lock(mutex_);
    free_.push_back(std::exchange(in_use_[std::size_t(ty)], nullptr));
  }

 private:
  Film* film_;
  int width_;
  std::mutex mutex_;
  std::vector<Color*> in_use_;  // per row of tiles: its buffer while it renders
  std::vector<Color*> free_;
  std::vector<std::unique_ptr<Color[]>> owned_;
};

class PixelSampler {
 public:
  PixelSampler(const Scene& scene, const RenderOptions& options, IndirectLighting radiosity = {})
      : scene_(scene), options_(options), radiosity_(radiosity) {}

  // The pixel's centre sample; `share`, when not null (alpha output), gets its background
  // share (Film::background_share). So for every sampling function below.
  Color centre(int x, int y, ThreadState& thread, double* share = nullptr) const {
    if (scene_.camera.focal_blur.enabled) [[unlikely]]
      return blurred(x, y, 0.5, 0.5, 1.0, 0, thread, share);
    return at(x, y, 0.5, 0.5, thread, share);
  }

  // centre() for every pixel of the tile, one ray at a time: for a camera with focal blur
  // (each pixel its own adaptive run of lens rays) or a normal.
  void pixel_centres(const TileRow& row, int x0, int y0, int x1, int y1, ThreadState& thread) const {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) row.at(x, y) = centre(x, y, thread, row.share_at(x, y));
  }

  // Focal blur (scene/focal_blur.hpp): the mean of lens rays through points of the square of
  // side `extent` (pixels) centred at (x + cx, y + cy), taken until the estimate passes the
  // confidence test or there are max_samples. `sub` tells the pixel's sample sets apart (0
  // the centre's, k + 1 an antialiasing sample's), so that each has its own rotation of the
  // Halton points.
  Color blurred(int x, int y, double cx, double cy, double extent, int sub, ThreadState& thread,
                double* share = nullptr) const {
    const FocalBlur& fb = scene_.camera.focal_blur;
    const std::uint64_t key = (std::uint64_t(std::uint32_t(x)) << 32) ^ std::uint64_t(std::uint32_t(y));
    const std::uint64_t h = mix64(mix64(key) ^ (std::uint64_t(sub) << 8 | 0x5a));
    // The Cranley–Patterson shifts, 16 bits each, of the four Halton dimensions.
    auto shift = [&](int d) { return double((h >> (16 * d)) & 0xffff) * 0x1.0p-16; };
    const double s0 = shift(0), s1 = shift(1), s2 = shift(2), s3 = shift(3);
    auto wrap = [](double v) { return v >= 1 ? v - 1 : v; };
    Color sum, sum_of_squares;
    double share_sum = 0;
    int n = 0;
    for (int k = 1; k <= fb.max_samples; ++k) {
      const double u = wrap(radical_inverse(std::uint32_t(k), 2) + s0);
      const double v = wrap(radical_inverse(std::uint32_t(k), 3) + s1);
      const double px = wrap(radical_inverse(std::uint32_t(k), 5) + s2);
      const double py = wrap(radical_inverse(std::uint32_t(k), 7) + s3);
      Ray pixel_ray;
      // Perspective cameras only (camera.hpp): there is always a ray. The
      // camera normal tilts it before the lens: the focal point lies along the tilted ray.
      scene_.camera.perturbed_ray_through(x + cx + (px - 0.5) * extent, y + cy + (py - 0.5) * extent, options_.width,
                                options_.height, pixel_ray);
      double a, b;
      fb.lens_point(u, v, a, b);
      double ray_share = 0;
      const Color c = trace(scene_, fb.through_lens(pixel_ray, scene_.camera.view, a, b), thread.counters,
                            &thread.hints, radiosity_, share ? &ray_share : nullptr);
      share_sum += ray_share;
      sum += c;
      sum_of_squares += c * c;
      ++n;
      if (n >= fb.min_samples && n >= 2 && fb.converged(sum, sum_of_squares, n)) break;
    }
    if (share) *share = share_sum / n;
    return sum * (1.0 / n);
  }

  // centre() for every pixel of the tile [x0, x1) × [y0, y1), the nearest hits found for
  // blocks of packet_width × packet_height neighbouring pixels at once (one Embree packet).
  // kAlpha: the row has background shares to fill (compiled apart, so that a render without
  // alpha output tests nothing per pixel).
  template <bool kAlpha>
  void centres(const TileRow& row, int x0, int y0, int x1, int y1, ThreadState& thread) const {
    constexpr int packet_width = 4, packet_height = 2;
    static_assert(packet_width * packet_height == EmbreeScene::packet_size);
    std::array<Ray, EmbreeScene::packet_size> rays;
    std::array<std::optional<Hit>, EmbreeScene::packet_size> hits;
    std::array<std::pair<int, int>, EmbreeScene::packet_size> pixels;
    std::array<Color, EmbreeScene::packet_size> colours;
    std::array<double, EmbreeScene::packet_size> shares;
    for (int by = y0; by < y1; by += packet_height)
      for (int bx = x0; bx < x1; bx += packet_width) {
        std::size_t n = 0;
        for (int y = by; y < std::min(by + packet_height, y1); ++y)
          for (int x = bx; x < std::min(bx + packet_width, x1); ++x) {
            // A pixel the projection casts no ray through is black (POV-Ray's rule).
            if (scene_.camera.ray_through(x + 0.5, y + 0.5, options_.width, options_.height, rays[n])) [[likely]] {
              pixels[n++] = {x, y};
            } else {
              row.at(x, y) = Color(0.0);
              if constexpr (kAlpha) *row.share_at(x, y) = no_ray_share;
            }
          }
        if (n == 0) continue;
        scene_.accel->closest_hits(std::span<const Ray>(rays.data(), n), 0.0, std::span(hits.data(), n));
        trace_found_packet(scene_, std::span<const Ray>(rays.data(), n),
                           std::span<const std::optional<Hit>>(hits.data(), n), std::span(colours.data(), n),
                           thread.counters, &thread.hints, radiosity_,
                           kAlpha ? std::span(shares.data(), n) : std::span<double>());
        for (std::size_t i = 0; i < n; ++i) row.at(pixels[i].first, pixels[i].second) = colours[i];
        if constexpr (kAlpha)
          for (std::size_t i = 0; i < n; ++i) *row.share_at(pixels[i].first, pixels[i].second) = shares[i];
      }
  }

  // The sum of n × n samples in cells of 1/n, each moved by up to ±jitter/2 of a cell
  // (and of their background shares into *share_sum, when not null).
  Color grid_sum(int x, int y, int n, double jitter, ThreadState& thread, double* share_sum = nullptr) const {
    Color sum;
    double shares = 0, sample_share = 0;
    double* const sample = share_sum ? &sample_share : nullptr;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int k = j * n + i;
        const double dx = (i + 0.5 + jitter * jitter_of(x, y, k, 0)) / n;
        const double dy = (j + 0.5 + jitter * jitter_of(x, y, k, 1)) / n;
        sum += scene_.camera.focal_blur.enabled ? blurred(x, y, dx, dy, 1.0 / n, k + 1, thread, sample)
                                                : at(x, y, dx, dy, thread, sample);
        shares += sample_share;
      }
    if (share_sum) *share_sum = shares;
    return sum;
  }

  // A pixel the projection casts no ray through is black; with alpha output it is also
  // clear (nothing is there), as in the background.
  static constexpr double no_ray_share = 1.0;

 private:
  Color at(int x, int y, double dx, double dy, ThreadState& thread, double* share) const {
    if (scene_.camera.mesh) [[unlikely]]
      return mesh_camera_mean(x + dx, y + dy, thread, share);
    std::optional<Ray> ray = scene_.camera.ray_through(x + dx, y + dy, options_.width, options_.height);
    if (!ray) {  // no ray: black, as in the packet path
      if (share) *share = no_ray_share;
      return Color(0.0);
    }
    if (scene_.camera.normal) [[unlikely]]
      scene_.camera.perturb(*ray, 2.0 * (x + dx) / options_.width - 1.0, 1.0 - 2.0 * (y + dy) / options_.height);
    return trace(scene_, *ray, thread.counters, &thread.hints, radiosity_, share);
  }

  // A mesh camera's pixel (scene/mesh_camera.hpp): the mean of the rays that have a face,
  // black without one; with a max distance each ray sees only what lies that near.
  Color mesh_camera_mean(double px, double py, ThreadState& thread, double* share) const {
    const MeshCamera& camera = *scene_.camera.mesh;
    Color sum;
    double share_sum = 0, ray_share = 0;
    double* const sample = share ? &ray_share : nullptr;
    int n = 0;
    for (int k = 0; k < camera.rays_per_pixel(); ++k) {
      Ray ray;
      if (!camera.ray(k, px, py, options_.width, options_.height, ray)) continue;
      if (camera.max_distance() > 0) {
        // The ray is unit, so t is the distance; past it, the background.
        const std::optional<Hit> hit = scene_.accel->closest_hit(ray, 0.0, camera.max_distance(),
                                                                  EmbreeScene::HitFilter::all, EmbreeScene::camera_rays);
        Color c;
        trace_found_packet(scene_, std::span<const Ray>(&ray, 1), std::span<const std::optional<Hit>>(&hit, 1),
                           std::span<Color>(&c, 1), thread.counters, &thread.hints, radiosity_,
                           sample ? std::span<double>(sample, 1) : std::span<double>());
        sum += c;
      } else {
        sum += trace(scene_, ray, thread.counters, &thread.hints, radiosity_, sample);
      }
      share_sum += ray_share;
      ++n;
    }
    if (share) *share = n > 0 ? share_sum / n : no_ray_share;
    return n > 0 ? sum * (1.0 / n) : Color(0.0);
  }

  const Scene& scene_;
  const RenderOptions& options_;
  IndirectLighting radiosity_;  // the final pass's, read-only
};

// POV-Ray compares neighbours after encoding with the antialias gamma relative to the
// working gamma.
Color aa_encoded(const Color& c, double exponent) {
  auto e = [&](double v) { return std::pow(std::max(v, 0.0), exponent); };
  return {e(c.r), e(c.g), e(c.b)};
}

double colour_distance(const Color& a, const Color& b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

// Renders one tile with antialiasing method 1. The centre samples of the tile and of a
// one-pixel frame around it decide which pixels are refined; a pixel is refined when it
// differs from any of its four neighbours (POV-Ray compares each pixel with its left and
// top neighbours and refines both), so the decision does not depend on tile borders.
void render_tile_antialiased(const PixelSampler& sampler, const RenderOptions& options, const Scene& scene, const TileRow& row,
                             int x0, int y0, int x1, int y1, ThreadState& thread) {
  const Antialiasing& aa = options.antialiasing;
  const int fx0 = std::max(x0 - 1, 0), fy0 = std::max(y0 - 1, 0);
  const int fx1 = std::min(x1 + 1, options.width), fy1 = std::min(y1 + 1, options.height);
  const int fw = fx1 - fx0;
  std::vector<Color> centre(std::size_t(fw) * (fy1 - fy0)), encoded(centre.size());
  // With alpha output, the centres' background shares: POV-Ray adds their difference,
  // linear (not AA-gamma encoded), to the colour distance (measured: a black sphere with
  // transmit 0.5 over the clear background, shares 0.25 and 1, is refined at +A0.7 and not
  // at +A0.8; an opaque black one over it, the colours all 0, at +A0.9).
  const bool alpha = row.background_shares != nullptr;
  std::vector<double> centre_share(alpha ? centre.size() : 0);
  const double exponent = scene.encoding.working_gamma / aa.gamma;
  for (int y = fy0; y < fy1; ++y)
    for (int x = fx0; x < fx1; ++x) {
      const std::size_t i = std::size_t(y - fy0) * fw + (x - fx0);
      centre[i] = sampler.centre(x, y, thread, alpha ? &centre_share[i] : nullptr);
      encoded[i] = aa_encoded(centre[i], exponent);
    }
  auto idx = [&](int x, int y) { return std::size_t(y - fy0) * fw + (x - fx0); };
  const int n = aa.depth;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::size_t here = idx(x, y);
      const Color& e = encoded[here];
      auto differs = [&](std::size_t other) {
        const double share_distance = alpha ? std::abs(centre_share[here] - centre_share[other]) : 0.0;
        return colour_distance(e, encoded[other]) + share_distance >= aa.threshold;
      };
      bool refine = false;
      if (x > fx0) refine |= differs(idx(x - 1, y));
      if (x + 1 < fx1) refine |= differs(idx(x + 1, y));
      if (y > fy0) refine |= differs(idx(x, y - 1));
      if (y + 1 < fy1) refine |= differs(idx(x, y + 1));
      const Color c = centre[here];
      if (!refine) {
        row.at(x, y) = c;
        if (alpha) *row.share_at(x, y) = centre_share[here];
        continue;
      }
      // The mean of the centre and the n × n samples, the shares as the colours.
      double share_sum = 0;
      row.at(x, y) =
          (c + sampler.grid_sum(x, y, n, aa.jitter, thread, alpha ? &share_sum : nullptr)) * (1.0 / (n * n + 1));
      if (alpha) *row.share_at(x, y) = (centre_share[here] + share_sum) / (n * n + 1);
    }
}

// Renders into `film`, or (null) into a TileRowStore's pool, handing every row to rows_done.
RenderResult render_into(const Scene& scene, const RenderOptions& options, Film* film) {
  RenderResult result{film ? std::move(*film) : Film(0, 0), {}, false};
  const int tiles_x = (options.width + tile_size - 1) / tile_size;
  const int tiles_y = (options.height + tile_size - 1) / tile_size;
  TileRowStore rows(film ? &result.film : nullptr, options.width, tiles_y);
  // Radiosity's pretrace passes fill its cache before any tile starts; the tiles only read it.
  // Photons are shot first (radiosity's gathering rays see their light too).
  std::optional<PhotonLighting> photons;
  if (scene.photons && !scene.photon_targets.empty()) photons.emplace(shoot_photons(scene));
  // Where no photon was stored the scene renders as without photons (POV-Ray 3.7, measured:
  // a glass target hidden behind a clear ball that is no target, or one whose photons land
  // only where collect is off, casts its shadow as without photons, not a black one; with
  // photons stored elsewhere in the scene its shadow is black).
  if (photons && photons->map.size() == 0 && photons->media_map.size() == 0) photons.reset();
  const PhotonLighting* photon_map = photons ? &*photons : nullptr;
  std::optional<RadiosityRender> radiosity;
  if (scene.radiosity) radiosity.emplace(scene, options.width, options.height, result.rays, options.cancel, photon_map);
  const IndirectLighting final_pass{radiosity ? &radiosity->final_pass() : nullptr, nullptr, photon_map};
  tbb::enumerable_thread_specific<ThreadState> threads;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::atomic<bool> stop{false};
  // Tiles still to finish in each row of tiles; the tile that brings a row to zero reports
  // it (the acquire-release decrement makes the other tiles' pixels visible to that thread).
  std::unique_ptr<std::atomic<int>[]> tiles_missing;
  if (options.rows_done) {
    tiles_missing = std::make_unique<std::atomic<int>[]>(std::size_t(tiles_y));
    for (int ty = 0; ty < tiles_y; ++ty) tiles_missing[ty].store(tiles_x, std::memory_order_relaxed);
  }

  tbb::parallel_for(0, tiles_x * tiles_y, [&](int tile) {
    if (stop.load(std::memory_order_relaxed)) return;
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
      stop = true;
      return;
    }
    // Embree asks for flush-to-zero and denormals-are-zero on every tracing thread.
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    ThreadState& local = threads.local();
    const int x0 = (tile % tiles_x) * tile_size, y0 = (tile / tiles_x) * tile_size;
    const int x1 = std::min(x0 + tile_size, options.width), y1 = std::min(y0 + tile_size, options.height);
    try {  // no exception may escape a TBB task
      // The final pass's samples made where the cache had none, kept for the rest of this tile
      // only (its pixels run in a fixed order, so the image still does not depend on threads).
      std::optional<IrradianceCache> tile_samples;
      if (final_pass.pass) [[unlikely]]
        tile_samples.emplace(final_pass.pass->settings->error_bound);
      const PixelSampler sampler(scene, options, {final_pass.pass, tile_samples ? &*tile_samples : nullptr, photon_map});
      const int ty = tile / tiles_x;
      const TileRow row = rows.take(ty);
      if (options.antialiasing.enabled) {
        render_tile_antialiased(sampler, options, scene, row, x0, y0, x1, y1, local);
      } else if (options.samples > 1) {
        const int n = options.samples;
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) {
            double* share = row.share_at(x, y);
            row.at(x, y) = sampler.grid_sum(x, y, n, 1.0, local, share) * (1.0 / (n * n));
            if (share) *share /= n * n;
          }
      } else if (scene.camera.needs_pixel_rays()) [[unlikely]] {
        sampler.pixel_centres(row, x0, y0, x1, y1, local);
      } else if (row.background_shares) [[unlikely]] {
        sampler.centres<true>(row, x0, y0, x1, y1, local);
      } else {
        sampler.centres<false>(row, x0, y0, x1, y1, local);
      }
      if (tiles_missing && tiles_missing[ty].fetch_sub(1, std::memory_order_acq_rel) == 1) {
        options.rows_done(FilmRows{options.width, y0, y1, row.pixels, row.background_shares});
        rows.give_back(ty);
      }
    } catch (...) {
      std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
    if (options.pixels_done) *options.pixels_done += std::int64_t(x1 - x0) * (y1 - y0);
  });

  if (failure) std::rethrow_exception(failure);
  for (const ThreadState& t : threads) result.rays += t.counters;
  result.cancelled = stop.load() && !failure;
  return result;
}

}  // namespace

RenderResult render(const Scene& scene, const RenderOptions& options) {
  if (options.keep_film) return render(scene, options, Film(options.width, options.height));
  if (!options.rows_done) throw std::invalid_argument("render: without a kept film the rows must go to rows_done");
  if (options.alpha) throw std::invalid_argument("render: alpha output needs a kept film");
  return render_into(scene, options, nullptr);
}

RenderResult render(const Scene& scene, const RenderOptions& options, Film film) {
  if (film.width != options.width || film.height != options.height ||
      film.pixels.size() != std::size_t(options.width) * std::size_t(options.height))
    throw std::invalid_argument("render: the film is not the size of the image");
  if (options.alpha)
    film.background_share.assign(film.pixels.size(), 0.0);
  else
    film.background_share.clear();
  return render_into(scene, options, &film);
}

}  // namespace solidray
