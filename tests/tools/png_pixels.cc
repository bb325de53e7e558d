// Prints the decoded pixels of a PNG file, so that tests and the golden-hash script compare
// images by what they show rather than by how an encoder compressed them.
//
//   png_pixels FILE.png   ->  stdout: "WIDTH HEIGHT CHANNELS\n" then the raw 8-bit pixels,
//                             row-major, row 0 first; exit 1 with a message when unreadable.
#include <stb/stb_image.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: png_pixels FILE.png\n");
    return 2;
  }
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels = stbi_load(argv[1], &width, &height, &channels, 0);
  if (pixels == nullptr) {
    std::fprintf(stderr, "png_pixels: %s: %s\n", argv[1], stbi_failure_reason());
    return 1;
  }
  std::printf("%d %d %d\n", width, height, channels);
  const auto bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                     static_cast<std::size_t>(channels);
  const bool ok = std::fwrite(pixels, 1, bytes, stdout) == bytes;
  stbi_image_free(pixels);
  return ok ? 0 : 1;
}
