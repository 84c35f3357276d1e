#include "dusk/gl/context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <fmt/format.h>

#include <functional>

#include <vector>

#include "dusk/error.h"

namespace dusk::gl {

GlBackend parseGlBackend(const std::string& name) {
  if (name == "osmesa") return GlBackend::kOsmesa;
  if (name == "egl") return GlBackend::kEgl;
  throw usageError(fmt::format("--gl {}: expected osmesa or egl", name));
}

const char* glBackendName(GlBackend backend) { return backend == GlBackend::kOsmesa ? "osmesa" : "egl"; }

namespace {

void* openLibrary(const char* const* names, const char* what) {
  std::string errors;
  for (const char* const* n = names; *n; ++n) {
    if (void* h = ::dlopen(*n, RTLD_NOW | RTLD_LOCAL)) return h;
    errors += fmt::format("{}{}", errors.empty() ? "" : "; ", ::dlerror());
  }
  throw runtimeError(fmt::format("cannot load {}: {}", what, errors));
}

template <typename F>
F symbol(void* lib, const char* name, const char* what) {
  void* p = ::dlsym(lib, name);
  if (!p) throw runtimeError(fmt::format("{} has no {}", what, name));
  return reinterpret_cast<F>(p);
}

// Runs its function when it goes: the owner of a native handle made inside a constructor that may
// still throw (members are destroyed then, the destructor is not).
class Releaser {
 public:
  Releaser() = default;
  Releaser(const Releaser&) = delete;
  Releaser& operator=(const Releaser&) = delete;
  ~Releaser() {
    if (release_) release_();
  }
  void set(std::function<void()> release) { release_ = std::move(release); }

 private:
  std::function<void()> release_;
};

// --- OSMesa ---------------------------------------------------------------------------------
class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    static const char* const kNames[] = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so", nullptr};
    lib_ = openLibrary(kNames, "OSMesa (libosmesa6; Mesa 25.1 and later have no OSMesa: use --gl egl)");
    auto create = symbol<OSMesaContext (*)(const int*, OSMesaContext)>(lib_, "OSMesaCreateContextAttribs", "libOSMesa");
    auto make_current = symbol<GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei)>(lib_, "OSMesaMakeCurrent", "libOSMesa");
    get_proc_ = symbol<OSMESAproc (*)(const char*)>(lib_, "OSMesaGetProcAddress", "libOSMesa");
    destroy_ = symbol<void (*)(OSMesaContext)>(lib_, "OSMesaDestroyContext", "libOSMesa");
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    ctx_ = create(attribs, nullptr);
    if (!ctx_) throw runtimeError("OSMesa could not create an OpenGL 4.5 core context (is Mesa's llvmpipe too old?); try --gl egl");
    release_context_.set([this] { destroy_(ctx_); });
    if (!make_current(ctx_, placeholder_, GL_UNSIGNED_BYTE, 1, 1)) throw runtimeError("OSMesaMakeCurrent failed");
    backend_ = GlBackend::kOsmesa;
    platform_ = "osmesa";
    self_ = this;
    load([](const char* name) { return reinterpret_cast<void*>(self_->get_proc_(name)); });
  }
  // The library stays loaded: Mesa does not support being unloaded and reloaded.

 private:
  void* lib_ = nullptr;
  OSMesaContext ctx_ = nullptr;
  OSMESAproc (*get_proc_)(const char*) = nullptr;
  void (*destroy_)(OSMesaContext) = nullptr;
  unsigned char placeholder_[4] = {};
  Releaser release_context_;
  static inline thread_local OsmesaContext* self_ = nullptr;
};

// --- EGL ------------------------------------------------------------------------------------
class EglContext final : public GlContext {
 public:
  EglContext() {
    static const char* const kNames[] = {"libEGL.so.1", "libEGL.so", nullptr};
    lib_ = openLibrary(kNames, "EGL (libegl1)");
    get_proc_ = symbol<void* (*)(const char*)>(lib_, "eglGetProcAddress", "libEGL");
    auto proc = [&](const char* name) {
      void* p = get_proc_(name);
      if (!p) p = ::dlsym(lib_, name);
      if (!p) throw runtimeError(fmt::format("EGL has no {}", name));
      return p;
    };
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(proc("eglGetPlatformDisplayEXT"));
    auto initialize = reinterpret_cast<PFNEGLINITIALIZEPROC>(proc("eglInitialize"));
    auto bind_api = reinterpret_cast<PFNEGLBINDAPIPROC>(proc("eglBindAPI"));
    auto choose_config = reinterpret_cast<PFNEGLCHOOSECONFIGPROC>(proc("eglChooseConfig"));
    auto create_context = reinterpret_cast<PFNEGLCREATECONTEXTPROC>(proc("eglCreateContext"));
    auto make_current = reinterpret_cast<PFNEGLMAKECURRENTPROC>(proc("eglMakeCurrent"));
    terminate_ = reinterpret_cast<PFNEGLTERMINATEPROC>(proc("eglTerminate"));
    destroy_context_ = reinterpret_cast<PFNEGLDESTROYCONTEXTPROC>(proc("eglDestroyContext"));
    std::string tried;
    // NVIDIA: the device platform. Mesa: surfaceless (its device platform lists only software).
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(get_proc_("eglQueryDevicesEXT"));
    auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(get_proc_("eglQueryDeviceStringEXT"));
    if (query_devices) {
      EGLDeviceEXT devices[16];
      EGLint count = 0;
      if (query_devices(16, devices, &count)) {
        for (EGLint i = 0; i < count && display_ == EGL_NO_DISPLAY; ++i) {
          const char* exts = query_device_string ? query_device_string(devices[i], EGL_EXTENSIONS) : nullptr;
          if (exts && std::string(exts).find("EGL_MESA_device_software") != std::string::npos) continue;
          EGLDisplay d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          EGLint major = 0, minor = 0;
          if (d != EGL_NO_DISPLAY && initialize(d, &major, &minor)) {
            display_ = d;
            platform_ = "device";
          }
        }
      }
      tried += "device";
    }
    if (display_ == EGL_NO_DISPLAY) {
      EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      EGLint major = 0, minor = 0;
      if (d != EGL_NO_DISPLAY && initialize(d, &major, &minor)) {
        display_ = d;
        platform_ = "surfaceless";
      }
      tried += tried.empty() ? "surfaceless" : ", surfaceless";
    }
    if (display_ == EGL_NO_DISPLAY) throw runtimeError(fmt::format("EGL: no display could be initialized (tried {}); try --gl osmesa", tried));
    release_display_.set([this] { terminate_(display_); });
    if (!bind_api(EGL_OPENGL_API)) throw runtimeError("EGL: eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!choose_config(display_, config_attribs, &config, 1, &configs) || configs == 0) {
      throw runtimeError("EGL: no OpenGL-capable config");
    }
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    ctx_ = create_context(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (ctx_ == EGL_NO_CONTEXT) throw runtimeError(fmt::format("EGL ({}) could not create an OpenGL 4.5 core context; try --gl osmesa", platform_));
    release_context_.set([this] { destroy_context_(display_, ctx_); });
    if (!make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_)) throw runtimeError("EGL: eglMakeCurrent without a surface failed");
    backend_ = GlBackend::kEgl;
    self_ = this;
    load([](const char* name) { return self_->get_proc_(name); });
  }
 private:
  void* lib_ = nullptr;
  void* (*get_proc_)(const char*) = nullptr;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  PFNEGLTERMINATEPROC terminate_ = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context_ = nullptr;
  Releaser release_display_, release_context_;  // the context goes first
  static inline thread_local EglContext* self_ = nullptr;
};

}  // namespace

void GlContext::load(void* (*get_proc)(const char*)) {
  std::vector<std::string> missing;
#define DUSK_GL_LOAD(type, name)                                          \
  gl_.name = reinterpret_cast<type>(get_proc("gl" #name));                \
  if (!gl_.name) missing.push_back("gl" #name);
  DUSK_GL_FUNCTIONS(DUSK_GL_LOAD)
#undef DUSK_GL_LOAD
  if (!missing.empty()) {
    throw runtimeError(fmt::format("the {} OpenGL context lacks {} (OpenGL 4.5 core is needed)", glBackendName(backend_), missing.front()));
  }
}

std::unique_ptr<GlContext> GlContext::create(GlBackend backend) {
  if (backend == GlBackend::kEgl) return std::make_unique<EglContext>();
  return std::make_unique<OsmesaContext>();
}

GlInfo GlContext::info() const {
  auto str = [&](GLenum e) {
    const GLubyte* s = gl_.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  return {glBackendName(backend_), platform_, str(GL_VENDOR), str(GL_RENDERER), str(GL_VERSION), str(GL_SHADING_LANGUAGE_VERSION)};
}

void GlContext::check(const char* what) const {
  GLenum e = gl_.GetError();
  if (e != GL_NO_ERROR) throw runtimeError(fmt::format("OpenGL error 0x{:04x} in {}", e, what));
}

}  // namespace dusk::gl
