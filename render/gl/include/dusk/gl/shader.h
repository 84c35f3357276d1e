// GLSL sources and programs.
//
// Shaders live under shaders/ (shared code in shaders/common/) and are compiled into the binary;
// with a shader directory (`--shader-dir DIR`) they are read from disk instead. `#include "x"`
// lines are resolved by dusk relative to the shader root, each file once, with `#line` markers
// so that the driver's messages name file and line: a compile or link error is a runtime Error
// (exit 1) quoting the driver's log with the numbers turned back into file:line.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "dusk/gl/context.h"
#include "dusk/gl/object.h"

namespace dusk::gl {

// Sources made at run time (OpenColorIO's display transform), by the name they are included as;
// they come before the files under shaders/.
using GeneratedSources = std::map<std::string, std::string>;

struct ShaderSource {
  std::string text;                // ready for glShaderSource
  std::vector<std::string> files;  // index = GLSL source-string number used in #line
};

// Reads shaders/<name> (embedded, or from shader_dir) with its includes resolved.
ShaderSource loadShader(const std::string& name, const std::optional<std::filesystem::path>& shader_dir = {},
                        const GeneratedSources& generated = {});
// Rewrites "N:L(C)" / "N(L)" source references of a driver log as "file:L".
std::string mapShaderLog(const std::string& log, const ShaderSource& source);

class Program {
 public:
  // Compiles and links a vertex and a fragment shader (names under shaders/).
  Program(const GlContext& context, const std::string& vertex, const std::string& fragment,
          const std::optional<std::filesystem::path>& shader_dir = {}, const GeneratedSources& generated = {});
  // Compiles and links a compute shader.
  static Program compute(const GlContext& context, const std::string& name, const std::optional<std::filesystem::path>& shader_dir = {});
  Program(Program&&) noexcept = default;
  GLuint id() const { return program_.id(); }
  GLint uniform(const char* name) const;
  // Sets a uniform by name (one the program does not use is ignored, as GL does): doubles are
  // given as floats, samplers as their texture unit (int).
  const Program& set(const char* name, int value) const;
  const Program& set(const char* name, float value) const;
  const Program& set(const char* name, double value) const { return set(name, static_cast<float>(value)); }
  const Program& set(const char* name, const glm::vec2& value) const;
  const Program& set(const char* name, const glm::vec3& value) const;
  const Program& set(const char* name, const glm::vec4& value) const;
  const Program& set(const char* name, const glm::mat4& value) const;

 private:
  explicit Program(const GlApi& gl) : gl_(gl) {}
  void link(const std::vector<GLuint>& shaders, const std::string& names);
  const GlApi& gl_;
  ProgramObject program_;
};

}  // namespace dusk::gl
