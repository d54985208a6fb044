// Compressing one rendered 800×600 frame's PNG scanlines: zlib level 2 (the PNG encoder's
// former step) against the scanline deflater (its step now), band by band on one thread as
// PngStreamEncoder cuts them. bench/png_deflate.cpp does the same on bench/scenes frames.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "image/image_codecs.hpp"
#include "image/zlib_bands.hpp"
#include "render/film.hpp"
#include "render/renderer.hpp"
#include "bench_scenes.hpp"

namespace solidray {
namespace {

// A checkered floor under a grid of shaded spheres (bench_scenes.hpp), SUB-filtered into
// scanlines.
struct Frame {
  std::vector<std::uint8_t> filtered;
  std::size_t line = 0, band = 0;
};

const Frame& frame() {
  static const Frame f = [] {
    const SceneDescription d = bench::spheres_on_a_plane(60);
    const Image image = encode_film(render(build_scene(d), RenderOptions{800, 600}).film, OutputEncoding{true, 1.0});
    Frame out;
    out.line = std::size_t(image.width) * 3 + 1;
    out.band = (std::size_t(128) << 10) / out.line * out.line;
    out.filtered.resize(out.line * std::size_t(image.height));
    detail::filter_png_rows(image.samples.data(), image.width, 8, std::size_t(image.height), out.filtered.data());
    return out;
  }();
  return f;
}

template <class Compress>
void each_band(const Frame& f, std::vector<detail::ZlibBand>& bands, Compress&& compress) {
  bands.resize((f.filtered.size() + f.band - 1) / f.band);
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const std::size_t first = b * f.band;
    compress(f.filtered.data() + first, std::min(f.band, f.filtered.size() - first), b + 1 == bands.size(), bands[b]);
  }
}

void report(benchmark::State& state, const Frame& f, const std::vector<detail::ZlibBand>& bands) {
  state.SetBytesProcessed(std::int64_t(state.iterations() * f.filtered.size()));
  state.counters["compressed"] = double(detail::join_zlib_bands(bands, 1).size());
}

void BM_PngFrameZlibLevel2(benchmark::State& state) {
  const Frame& f = frame();
  std::vector<detail::ZlibBand> bands;
  for (auto _ : state)
    each_band(f, bands, [](const std::uint8_t* in, std::size_t n, bool last, detail::ZlibBand& band) {
      detail::compress_zlib_band(in, n, 2, last, band);
    });
  report(state, f, bands);
}
BENCHMARK(BM_PngFrameZlibLevel2)->Unit(benchmark::kMillisecond);

void BM_PngFrameScanlineDeflate(benchmark::State& state) {
  const Frame& f = frame();
  const detail::ScanlineLayout layout{3, f.line, 1};
  std::vector<detail::ZlibBand> bands;
  for (auto _ : state)
    each_band(f, bands, [&](const std::uint8_t* in, std::size_t n, bool last, detail::ZlibBand& band) {
      detail::compress_scanline_band(in, n, layout, last, band);
    });
  report(state, f, bands);
}
BENCHMARK(BM_PngFrameScanlineDeflate)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace solidray
