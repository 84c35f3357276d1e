// Headless OpenGL 4.5 core contexts: OSMesa (the default) and EGL (surfaceless on Mesa, the
// device platform on NVIDIA). Both libraries are loaded with dlopen when a context is made, so
// commands that never render (bake, diff, info) do not pay for loading them.
//
// A context renders only into framebuffer objects (see framebuffer.h); its default framebuffer is
// a 1x1 placeholder. Failing to make a context is a runtime Error (exit 1) that says which
// backend failed, why, and what to try.
#pragma once

#include <memory>
#include <string>

#include "dusk/gl/gl_api.h"

namespace dusk::gl {

enum class GlBackend { kOsmesa, kEgl };

// "osmesa" or "egl" to a backend; a usage Error naming the allowed values otherwise.
GlBackend parseGlBackend(const std::string& name);
const char* glBackendName(GlBackend backend);

struct GlInfo {
  std::string backend;   // osmesa | egl
  std::string platform;  // osmesa, surfaceless, device
  std::string vendor;
  std::string renderer;
  std::string version;
  std::string glsl_version;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  static std::unique_ptr<GlContext> create(GlBackend backend);
  const GlApi& gl() const { return gl_; }
  GlInfo info() const;
  // Throws a runtime Error naming `what` when glGetError reports an error.
  void check(const char* what) const;

 protected:
  GlApi gl_;
  std::string platform_;
  GlBackend backend_ = GlBackend::kOsmesa;
  void load(void* (*get_proc)(const char*));
};

}  // namespace dusk::gl
