#include "image/zlib_bands.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <tbb/global_control.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "image/image.hpp"
#include "image/image_codecs.hpp"

namespace solidray {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Compressible but not trivial: runs and ramps with noise, like filtered image rows.
Bytes sample_data(std::size_t size, unsigned seed) {
  std::mt19937 rng(seed);
  Bytes out(size);
  for (std::size_t i = 0; i < size; ++i) out[i] = std::uint8_t((i / 97) % 7 * 13 + (rng() % 4 == 0 ? rng() % 256 : 0));
  return out;
}

Bytes inflate_all(const Bytes& stream, std::size_t expected_size) {
  Bytes out(expected_size + 1);  // one spare byte: a stream that inflates to more fails
  uLongf size = uLongf(out.size());
  // uncompress checks the zlib header, the deflate blocks and the adler32 trailer.
  const int status = uncompress(out.data(), &size, stream.data(), uLong(stream.size()));
  EXPECT_EQ(status, Z_OK);
  out.resize(size);
  return out;
}

TEST(ZlibBands, EveryBandSplitInflatesToTheInput) {
  for (std::size_t size : {std::size_t(0), std::size_t(1), std::size_t(1000), std::size_t(300000)}) {
    const Bytes data = sample_data(size, unsigned(size));
    for (std::size_t band : {std::size_t(1), std::size_t(7), std::size_t(4096), std::size_t(1) << 20}) {
      if (band == 1 && size > 1000) continue;  // 300,000 one-byte bands: slow and adds nothing
      const Bytes z = detail::compress_zlib_in_bands(data.data(), data.size(), band, 2);
      ASSERT_GE(z.size(), 6u);
      EXPECT_EQ(z[0], 0x78);                         // deflate, 32 KiB window
      EXPECT_EQ((z[0] << 8 | z[1]) % 31, 0);         // the header's check bits
      EXPECT_EQ(inflate_all(z, size), data) << "size " << size << ", band " << band;
    }
  }
}

TEST(ZlibBands, OneBandIsExactlyWhatZlibWrites) {
  // A single band is deflate with zlib's defaults ended by Z_FINISH, as compress2 does: the
  // header, the blocks and the checksum must all match byte for byte.
  const Bytes data = sample_data(200000, 5);
  for (int level : {1, 2, 6, 9}) {
    Bytes expected(compressBound(uLong(data.size())));
    uLongf size = uLongf(expected.size());
    ASSERT_EQ(compress2(expected.data(), &size, data.data(), uLong(data.size()), level), Z_OK);
    expected.resize(size);
    EXPECT_EQ(detail::compress_zlib_in_bands(data.data(), data.size(), data.size(), level), expected) << level;
  }
}

TEST(ZlibBands, TheSameBytesForAnyThreadCount) {
  const Bytes data = sample_data(1 << 20, 9);
  Bytes one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = detail::compress_zlib_in_bands(data.data(), data.size(), 65536, 2);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = detail::compress_zlib_in_bands(data.data(), data.size(), 65536, 2);
  }
  EXPECT_EQ(one, two);
  // Sixteen bands lose a little to the fresh dictionaries, but not much.
  const Bytes single = detail::compress_zlib_in_bands(data.data(), data.size(), data.size(), 2);
  EXPECT_LT(double(one.size()), 1.05 * double(single.size()));
}

// The PNG encoder compresses its rows in bands: a frame tall enough for several bands, at 8
// and 16 bits, reads back sample for sample (through libpng, which checks every chunk's CRC
// and the zlib stream), and is the same file for one and two threads.
TEST(ZlibBands, PngFramesOfManyBandsReadBackAndDoNotDependOnThreads) {
  for (int bits : {8, 16}) {
    Image image;
    image.width = 301;
    image.height = 517;
    image.bits = bits;
    image.samples.resize(std::size_t(image.width) * image.height * 3);
    std::mt19937 rng{unsigned(bits)};
    for (std::size_t i = 0; i < image.samples.size(); ++i)
      image.samples[i] = std::uint16_t((i / 3 % 301 * 7 + i / 903 * 3 + rng() % 3) % (bits == 16 ? 65536 : 256));
    Bytes one, two;
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      one = detail::encode_png(image);
    }
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      two = detail::encode_png(image);
    }
    EXPECT_EQ(one, two) << bits << " bits";
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("solidray_zlib_bands_" + std::to_string(::getpid()) + ".png");
    {
      std::ofstream out(file, std::ios::binary);
      out.write(reinterpret_cast<const char*>(one.data()), std::streamsize(one.size()));
    }
    const Image back = read_png(file);
    std::filesystem::remove(file);
    EXPECT_EQ(back.width, image.width);
    EXPECT_EQ(back.height, image.height);
    EXPECT_EQ(back.bits, bits);
    EXPECT_EQ(back.samples, image.samples) << bits << " bits";
  }
}

}  // namespace
}  // namespace solidray
