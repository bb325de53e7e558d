#include "sensors/png_encoder.h"

#include <png.h>

#include <csetjmp>
#include <stdexcept>

namespace vtr {
namespace {

void append_to_string(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}

void no_flush(png_structp) {}

// zlib's fastest level and no row filter. Measured on the default ground test's own frames
// (128 x 128 previews, the 780 x 384 overlay), filter None was both the fastest and about the
// smallest of None, Sub, Up and Sub|Up at levels 1-2: the previews are mostly flat or black. A
// recorded frame went from about 25 ms (stb, level 8, a filter search per row) to about 2.5 ms;
// bench/recorder_bench.cc and the recording pair in bench/whole_run_bench.cc measure it.
constexpr int kZlibLevel = 1;
constexpr int kRowFilter = PNG_FILTER_NONE;

// libpng reports failure by longjmp; no C++ object with a destructor lives in this frame, and the
// output string belongs to the caller.
bool encode(const unsigned char* pixels, int width, int height, int channels, int bit_depth,
            std::string* out) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  const int colour = channels == 1   ? PNG_COLOR_TYPE_GRAY
                     : channels == 3 ? PNG_COLOR_TYPE_RGB
                                     : PNG_COLOR_TYPE_RGB_ALPHA;
  png_set_write_fn(png, out, append_to_string, no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height),
               bit_depth, colour, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, kZlibLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, kRowFilter);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);  // our samples are little-endian, PNG's big-endian
  const std::size_t stride = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels) *
                             static_cast<std::size_t>(bit_depth / 8);
  for (int row = 0; row < height; ++row)
    png_write_row(png, pixels + static_cast<std::size_t>(row) * stride);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string png_bytes(const std::vector<unsigned char>& pixels, int width, int height,
                      int channels) {
  if (width <= 0 || height <= 0 || (channels != 1 && channels != 3 && channels != 4) ||
      pixels.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                           static_cast<std::size_t>(channels)) {
    throw std::runtime_error("png_bytes: image sizes do not match its pixels");
  }
  std::string out;
  out.reserve(pixels.size() / 4 + 1024);
  if (!encode(pixels.data(), width, height, channels, 8, &out))
    throw std::runtime_error("png_bytes: libpng could not encode the image");
  return out;
}

std::string png16_gray_bytes(const std::vector<std::uint16_t>& pixels, int width, int height) {
  if (width <= 0 || height <= 0 ||
      pixels.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw std::runtime_error("png16_gray_bytes: image sizes do not match its pixels");
  }
  std::string out;
  out.reserve(pixels.size() + 1024);
  if (!encode(reinterpret_cast<const unsigned char*>(pixels.data()), width, height, 1, 16, &out))
    throw std::runtime_error("png16_gray_bytes: libpng could not encode the image");
  return out;
}

}  // namespace vtr
