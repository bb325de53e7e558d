#include "engine/render/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace vtr {
namespace {

class OsmesaContext {
 public:
  OsmesaContext() {
    // llvmpipe reads LP_NUM_THREADS when the first context is made. Unless the user chose, it
    // rasterises on this thread: on 2 cores the hand-off to rasteriser threads costs ~0.35 ms a
    // frame, so 128x128 LiDAR frames of up to 50k triangles are 1.6-2x faster without them and
    // sweeps run one process per CPU (bench/RESULTS.md). Hundreds of thousands of triangles in
    // view gain from threads: set LP_NUM_THREADS=N for those.
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_ACCUM_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) {
      throw std::runtime_error(
          "OSMesa could not create an OpenGL 4.5 core context (is Mesa's llvmpipe available?)");
    }
  }
  ~OsmesaContext() { OSMesaDestroyContext(context_); }

  void make_current() {
    // The default framebuffer is a 1x1 dummy: every camera draws into its own FBO.
    if (!OSMesaMakeCurrent(context_, dummy_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> dummy_ = std::vector<unsigned char>(4);
};

}  // namespace

void make_osmesa_context_current() {
  static OsmesaContext context;  // one per process, created on first use
  context.make_current();
}

}  // namespace vtr
