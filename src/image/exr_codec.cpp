// The OpenEXR codec, built as a module of its own (libsolidray_exr.so) that exr_io.cpp loads
// with dlopen the first time an EXR file is written or read: OpenEXR and the three libraries
// it needs (Iex, IlmThread, Imath) carry ~3,700 symbol relocations that the dynamic loader
// would otherwise resolve at every start of the program, EXR or not (see docs/performance.md).
//
// The image is encoded into memory through an Imf::OStream, so that the file itself is
// written by the same atomic writer as PNG and PPM (image_writer.cpp). No exception leaves
// the module: each entry point reports a failure as a message and returns false.

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "image/exr_module.hpp"
#include "image/float_image.hpp"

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

}  // namespace

}  // namespace solidray

using solidray::FloatImage;

extern "C" bool solidray_exr_encode(const FloatImage* image, std::vector<std::uint8_t>* bytes, std::string* error) {
  try {
    Imf::Header header(image->width, image->height);
    header.compression() = Imf::ZIP_COMPRESSION;
    const std::size_t stride = image->channels.size() * sizeof(float);
    Imf::FrameBuffer frame;
    auto* base = const_cast<char*>(reinterpret_cast<const char*>(image->samples.data()));
    for (std::size_t c = 0; c < image->channels.size(); ++c) {
      header.channels().insert(image->channels[c], Imf::Channel(Imf::FLOAT));
      frame.insert(image->channels[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), stride,
                                                  stride * std::size_t(image->width)));
    }
    solidray::MemoryOutput stream(*bytes);
    Imf::OutputFile file(stream, header, 1);
    file.setFrameBuffer(frame);
    file.writePixels(image->height);
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
  } catch (...) {
    *error = "unknown error";
  }
  return false;
}

extern "C" bool solidray_exr_read(const char* path, FloatImage* image, std::string* error) {
  try {
    Imf::InputFile file(path, 1);
    const Imath::Box2i window = file.header().dataWindow();
    image->width = window.max.x - window.min.x + 1;
    image->height = window.max.y - window.min.y + 1;
    for (auto c = file.header().channels().begin(); c != file.header().channels().end(); ++c)
      image->channels.emplace_back(c.name());
    image->samples.resize(std::size_t(image->width) * image->height * image->channels.size());
    const std::size_t stride = image->channels.size() * sizeof(float);
    Imf::FrameBuffer frame;
    // The slices' base points at pixel (0, 0) of the data window's coordinates.
    char* origin = reinterpret_cast<char*>(image->samples.data()) -
                   (std::ptrdiff_t(window.min.x) * std::ptrdiff_t(stride) +
                    std::ptrdiff_t(window.min.y) * std::ptrdiff_t(stride) * image->width);
    for (std::size_t c = 0; c < image->channels.size(); ++c)
      frame.insert(image->channels[c],
                   Imf::Slice(Imf::FLOAT, origin + c * sizeof(float), stride, stride * std::size_t(image->width)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
  } catch (...) {
    *error = "unknown error";
  }
  return false;
}
