// Compiles and links every shader program of the renderer on a real GL 3.3 core
// context, and checks that no shader file is embedded without being used.
#include "gl_test_context.h"
#include "viewer/render/renderer.h"
#include "viewer/render/shader_program.h"

#include <embedded_shaders.h>

#include <epoxy/gl.h>

#include <set>
#include <string>

namespace nb::viewer::render {
namespace {

using ShaderCompileGlTest = testing::GlTest;

TEST_F(ShaderCompileGlTest, ContextIsCoreProfile33OrNewer) {
    GLint major = 0;
    GLint minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    EXPECT_GE(major * 10 + minor, 33);
    GLint profile = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
}

TEST_F(ShaderCompileGlTest, EveryProgramCompilesAndLinks) {
    ASSERT_FALSE(Renderer::programSpecs().empty());
    for (const ShaderProgramSpec& spec : Renderer::programSpecs()) {
        ShaderProgram program;
        std::string error;
        EXPECT_TRUE(program.build(spec, error)) << spec.name << ": " << error;
        EXPECT_TRUE(program.isValid()) << spec.name;
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << spec.name;
    }
}

TEST_F(ShaderCompileGlTest, EveryEmbeddedFileBelongsToAProgram) {
    std::set<std::string> used;
    for (const ShaderProgramSpec& spec : Renderer::programSpecs()) {
        for (std::string_view file : {spec.vertexFile, spec.geometryFile, spec.fragmentFile}) {
            if (!file.empty()) {
                used.emplace(file);
                EXPECT_TRUE(nb::shaders::findShaderSource(file).has_value()) << file;
            }
        }
    }
    for (const nb::shaders::ShaderSource& source : nb::shaders::allShaderSources()) {
        EXPECT_TRUE(used.contains(std::string(source.name))) << source.name << " is unused";
        EXPECT_FALSE(source.text.empty()) << source.name;
    }
}

TEST_F(ShaderCompileGlTest, BrokenSourceReportsTheFile) {
    ShaderProgram program;
    std::string error;
    const ShaderProgramSpec missing{"missing", "no_such.vert", "", "faces.frag"};
    EXPECT_FALSE(program.build(missing, error));
    EXPECT_NE(error.find("no_such.vert"), std::string::npos) << error;
    // A geometry shader is no vertex shader: the compiler's complaint names the file.
    const ShaderProgramSpec wrongStage{"wrong_stage", "lines.geom", "", "lines.frag"};
    error.clear();
    EXPECT_FALSE(program.build(wrongStage, error));
    EXPECT_NE(error.find("lines.geom"), std::string::npos) << error;
    EXPECT_FALSE(program.isValid());
}

TEST_F(ShaderCompileGlTest, RendererInitializes) {
    Renderer renderer;
    std::string error;
    ASSERT_TRUE(renderer.initialize(error)) << error;
    EXPECT_TRUE(renderer.isInitialized());
    const GlLimits limits = Renderer::queryLimits();
    EXPECT_GT(limits.maxRenderbufferSize, 0);
    renderer.releaseGl();
}

}  // namespace
}  // namespace nb::viewer::render
