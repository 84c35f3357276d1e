// Headless GL: both backends make a 4.5 core context, render into float framebuffers, and shader
// errors name the file and line of the source, includes resolved.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "dusk/error.h"
#include "dusk/gl/context.h"
#include "dusk/gl/framebuffer.h"
#include "dusk/gl/shader.h"
#include "test_support.h"

namespace dusk::gl {
namespace {

using ::testing::HasSubstr;

class Gl : public ::testing::TestWithParam<GlBackend> {};

TEST_P(Gl, MakesA45CoreContext) {
  auto ctx = GlContext::create(GetParam());
  GlInfo info = ctx->info();
  EXPECT_EQ(info.backend, glBackendName(GetParam()));
  EXPECT_THAT(info.version, HasSubstr("4.5"));
  EXPECT_THAT(info.version, HasSubstr("Core"));
  EXPECT_FALSE(info.renderer.empty());
}

TEST_P(Gl, RendersIntoFloatFramebuffers) {
  auto ctx = GlContext::create(GetParam());
  const GlApi& gl = ctx->gl();
  Program program(*ctx, "fullscreen.vert", "test/solid.frag");
  GLuint vao = 0;
  gl.CreateVertexArrays(1, &vao);
  for (bool full : {false, true}) {
    Framebuffer fb(*ctx, 8, 4, full ? GL_RGBA32F : GL_RGBA16F);
    fb.bind();
    gl.ClearColor(0, 0, 0, 0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(program.id());
    gl.ProgramUniform4f(program.id(), program.uniform("color"), 0.25f, 0.5f, 2.5f, 1.0f);  // > 1: float targets keep it
    gl.BindVertexArray(vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    ctx->check("draw");
    std::vector<float> px = fb.readColor();
    ASSERT_EQ(px.size(), 8u * 4u * 4u);
    const float lum = 0.2126f * 0.25f + 0.7152f * 0.5f + 0.0722f * 2.5f;
    for (size_t i = 0; i < px.size(); i += 4) {
      ASSERT_EQ(px[i], 0.25f);
      ASSERT_EQ(px[i + 1], 0.5f);
      ASSERT_EQ(px[i + 2], 2.5f);
      ASSERT_NEAR(px[i + 3], lum, full ? 1e-6f : 1e-3f);
    }
    EXPECT_EQ(fb.readDepth().size(), 8u * 4u);
  }
  gl.DeleteVertexArrays(1, &vao);
}

INSTANTIATE_TEST_SUITE_P(Backends, Gl, ::testing::Values(GlBackend::kOsmesa, GlBackend::kEgl),
                         [](const auto& p) { return std::string(glBackendName(p.param)); });

TEST(Shaders, IncludesAreResolvedOnceWithLineMarkers) {
  ShaderSource s = loadShader("test/solid.frag");
  ASSERT_EQ(s.files, (std::vector<std::string>{"test/solid.frag", "common/color.glsl"}));
  EXPECT_EQ(s.text.rfind("#version 450 core\n", 0), 0u);  // #version stays first
  EXPECT_THAT(s.text, HasSubstr("#line 1 1\n"));
  EXPECT_THAT(s.text, HasSubstr("float luminance(vec3 rgb)"));
  EXPECT_THROW(loadShader("no/such.frag"), Error);
}

TEST(Shaders, CompileErrorsNameTheFileAndLine) {
  test::TempDir dir;
  std::filesystem::create_directories(dir / "common");
  std::ofstream(dir / "common/broken.glsl") << "// helper\nfloat helper() {\n  return undefined_name;\n}\n";
  std::ofstream(dir / "bad.frag") << "#version 450 core\n#include \"common/broken.glsl\"\nout vec4 f;\nvoid main() { f = vec4(helper()); }\n";
  std::ofstream(dir / "fullscreen.vert") << "#version 450 core\nvoid main() { gl_Position = vec4(0); }\n";
  auto ctx = GlContext::create(GlBackend::kOsmesa);
  try {
    Program p(*ctx, "fullscreen.vert", "bad.frag", dir.path());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), ExitCode::kRuntime);
    EXPECT_THAT(e.what(), HasSubstr("cannot compile shader bad.frag"));
    EXPECT_THAT(e.what(), HasSubstr("shaders/common/broken.glsl:3"));
    EXPECT_THAT(e.what(), HasSubstr("undefined_name"));
  }
  EXPECT_EQ(mapShaderLog("0(7) : error C0000: x", ShaderSource{"", {"a.frag"}}), "shaders/a.frag:7 : error C0000: x");
}

}  // namespace
}  // namespace dusk::gl
