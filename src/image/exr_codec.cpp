// OpenEXR output: the image is encoded into memory through an Imf::OStream, so that the file
// itself is written by the same atomic writer as PNG and PPM (image_writer.cpp).

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <fmt/format.h>

#include <cstring>
#include <stdexcept>

#include "image/float_image.hpp"
#include "image/image_codecs.hpp"

namespace solidray {
namespace {

class MemoryOutput final : public Imf::OStream {
 public:
  explicit MemoryOutput(std::vector<std::uint8_t>& bytes) : Imf::OStream("memory"), bytes_(bytes) {}
  void write(const char c[], int n) override {
    // OpenEXR seeks back to patch the line-offset table, so writes may overwrite.
    if (position_ + std::size_t(n) > bytes_.size()) bytes_.resize(position_ + std::size_t(n));
    std::memcpy(bytes_.data() + position_, c, std::size_t(n));
    position_ += std::size_t(n);
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t pos) override { position_ = pos; }

 private:
  std::vector<std::uint8_t>& bytes_;
  std::size_t position_ = 0;
};

void validate(const FloatImage& image) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument(fmt::format("image size {}x{} is empty", image.width, image.height));
  if (image.channels.empty()) throw std::invalid_argument("image has no channels");
  if (image.samples.size() != std::size_t(image.width) * image.height * image.channels.size())
    throw std::invalid_argument("image sample count does not match its size");
}

}  // namespace

namespace detail {

std::vector<std::uint8_t> encode_exr(const FloatImage& image) {
  validate(image);
  std::vector<std::uint8_t> bytes;
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    const std::size_t stride = image.channels.size() * sizeof(float);
    Imf::FrameBuffer frame;
    auto* base = const_cast<char*>(reinterpret_cast<const char*>(image.samples.data()));
    for (std::size_t c = 0; c < image.channels.size(); ++c) {
      header.channels().insert(image.channels[c], Imf::Channel(Imf::FLOAT));
      frame.insert(image.channels[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), stride,
                                                 stride * std::size_t(image.width)));
    }
    MemoryOutput stream(bytes);
    Imf::OutputFile file(stream, header, 1);
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("OpenEXR encoding failed: ") + e.what());
  }
  return bytes;
}

}  // namespace detail

void write_exr(const FloatImage& image, const std::filesystem::path& path) {
  detail::write_file_atomically(detail::encode_exr(image), path);
}

FloatImage read_exr(const std::filesystem::path& path) {
  try {
    Imf::InputFile file(path.c_str(), 1);
    const Imath::Box2i window = file.header().dataWindow();
    FloatImage image;
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    for (auto c = file.header().channels().begin(); c != file.header().channels().end(); ++c)
      image.channels.emplace_back(c.name());
    image.samples.resize(std::size_t(image.width) * image.height * image.channels.size());
    const std::size_t stride = image.channels.size() * sizeof(float);
    Imf::FrameBuffer frame;
    // The slices' base points at pixel (0, 0) of the data window's coordinates.
    char* origin = reinterpret_cast<char*>(image.samples.data()) -
                   (std::ptrdiff_t(window.min.x) * std::ptrdiff_t(stride) +
                    std::ptrdiff_t(window.min.y) * std::ptrdiff_t(stride) * image.width);
    for (std::size_t c = 0; c < image.channels.size(); ++c)
      frame.insert(image.channels[c],
                   Imf::Slice(Imf::FLOAT, origin + c * sizeof(float), stride, stride * std::size_t(image.width)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("cannot read '{}': {}", path.string(), e.what()));
  }
}

}  // namespace solidray
