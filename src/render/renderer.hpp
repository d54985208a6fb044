#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "render/film.hpp"
#include "render/ray_counters.hpp"
#include "scene/scene.hpp"

namespace solidray {

// POV-Ray's antialiasing method 1 (+A): each pixel is traced at its centre; where its colour
// (AA-gamma encoded) differs from its left or top neighbour's by at least `threshold`
// (|Δr|+|Δg|+|Δb|), both pixels get depth × depth more samples, jittered by `jitter` of a
// cell from a hash of (pixel, sample), and the pixel is the mean of the 1 + depth² samples.
// With alpha output the background shares' difference (linear) adds to that distance, and
// the share is averaged like the colour (POV-Ray 3.7, measured).
struct Antialiasing {
  bool enabled = false;
  double threshold = 0.3;
  int depth = 3;        // +R
  double jitter = 1.0;  // +J amount (0: -J)
  double gamma = 2.5;   // Antialias_Gamma
};

struct RenderOptions {
  int width = 800;
  int height = 600;
  Antialiasing antialiasing;
  // --samples N: every pixel is the mean of N × N stratified samples (jittered within their
  // cells by a hash of pixel and sample). 1: one sample at the centre. Ignored under +A.
  int samples = 1;
  // +UA: the film also gets each pixel's background share (Film::background_share), the
  // colours premultiplied with the background left out, for an image with alpha. Needs
  // keep_film. Without it no ray carries a share (no cost for ordinary renders).
  bool alpha = false;
  // Optional: advanced by the number of pixels finished (for a progress display), and a
  // flag that stops the render early when set (Ctrl-C). Both may be null.
  std::atomic<std::int64_t>* pixels_done = nullptr;
  const std::atomic<bool>* cancel = nullptr;
  // Optional: called once for each row of tiles, rows [y0, y1) of the film, as soon as every
  // tile of it is finished (those rows of the film are then final), on the render thread
  // that finished the last of them; calls for different rows may run at the same time. An
  // encoder can so compress the image while the rest renders. Rows of a cancelled or failed
  // render may never be reported; an exception thrown here fails the render.
  std::function<void(const FilmRows& rows)> rows_done;
  // Whether the render keeps the whole film. Without it (only with rows_done; else
  // std::invalid_argument) each row of tiles is rendered into a buffer of its own, taken
  // from a small pool when the row's first tile starts and given back once rows_done has
  // had it, and RenderResult::film is empty: a program that encodes as it renders then
  // never touches the 24 bytes a pixel of a whole film (11.5 MB at 800×600; fresh memory
  // costs ~4–8 µs per 4 KB on the VMs measured). The pixels are the same either way.
  bool keep_film = true;
};

struct RenderResult {
  Film film;
  RayCounters rays;
  bool cancelled = false;
};

// Renders the scene in square tiles on the oneTBB thread pool (its size is set by the
// caller, e.g. with tbb::global_control). Every pixel depends only on the scene and its
// position, so the film is the same for any thread count or schedule.
// Throws std::runtime_error if tracing failed (the film is then not usable).
// With options.keep_film false the film is not kept (see RenderOptions).
RenderResult render(const Scene& scene, const RenderOptions& options);

// The same into a film the caller made beforehand (width × height of the options, else
// std::invalid_argument; its old pixels are all overwritten). A film is 24 bytes a pixel, and
// fresh memory is slow to fault in (~4 ms per MB on the 2-core VM measured: 25–60 ms for
// 800×600, all serial), so the program allocates it on another thread while it parses.
RenderResult render(const Scene& scene, const RenderOptions& options, Film film);

}  // namespace solidray
