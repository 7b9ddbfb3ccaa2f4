#include "viewer/render/shader_program.h"

#include <epoxy/gl.h>

#include <embedded_shaders.h>

#include <utility>
#include <vector>

namespace nb::viewer::render {
namespace {

std::string infoLog(GLuint object, bool isProgram) {
    GLint length = 0;
    if (isProgram) {
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    } else {
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    }
    std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
    if (length > 0) {
        if (isProgram) {
            glGetProgramInfoLog(object, length, nullptr, log.data());
        } else {
            glGetShaderInfoLog(object, length, nullptr, log.data());
        }
    }
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) {
        log.pop_back();
    }
    return log;
}

GLuint compileStage(GLenum stage, std::string_view file, std::string_view defines,
                    std::string& error) {
    const auto source = nb::shaders::findShaderSource(file);
    if (!source) {
        error = "shader file " + std::string(file) + " is not embedded";
        return 0;
    }
    GLuint shader = glCreateShader(stage);
    // #version must stay first: the defines go right after its line.
    const std::size_t lineEnd = source->find('\n');
    const std::size_t split = lineEnd == std::string_view::npos ? source->size() : lineEnd + 1;
    const char* texts[] = {source->data(), defines.empty() ? "" : defines.data(),
                           source->data() + split};
    const GLint lengths[] = {static_cast<GLint>(split), static_cast<GLint>(defines.size()),
                             static_cast<GLint>(source->size() - split)};
    glShaderSource(shader, 3, texts, lengths);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        error = std::string(file) + ": " + infoLog(shader, false);
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

}  // namespace

ShaderProgram::~ShaderProgram() {
    release();
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : _program(std::exchange(other._program, 0)), _uniforms(std::move(other._uniforms)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
    if (this != &other) {
        release();
        _program = std::exchange(other._program, 0);
        _uniforms = std::move(other._uniforms);
    }
    return *this;
}

bool ShaderProgram::build(const ShaderProgramSpec& spec, std::string& error) {
    release();
    std::vector<GLuint> stages;
    auto addStage = [&](GLenum stage, std::string_view file) {
        if (file.empty()) {
            return true;
        }
        GLuint shader = compileStage(stage, file, spec.defines, error);
        if (shader == 0) {
            return false;
        }
        stages.push_back(shader);
        return true;
    };
    bool ok = addStage(GL_VERTEX_SHADER, spec.vertexFile) &&
              addStage(GL_GEOMETRY_SHADER, spec.geometryFile) &&
              addStage(GL_FRAGMENT_SHADER, spec.fragmentFile);
    if (ok) {
        GLuint program = glCreateProgram();
        for (GLuint shader : stages) {
            glAttachShader(program, shader);
        }
        glLinkProgram(program);
        GLint linked = GL_FALSE;
        glGetProgramiv(program, GL_LINK_STATUS, &linked);
        if (linked == GL_TRUE) {
            _program = program;
        } else {
            std::string files(spec.vertexFile);
            for (std::string_view file : {spec.geometryFile, spec.fragmentFile}) {
                if (!file.empty()) {
                    files += ", " + std::string(file);
                }
            }
            error = "program " + std::string(spec.name) + " (" + files +
                    ") does not link: " + infoLog(program, true);
            glDeleteProgram(program);
            ok = false;
        }
    }
    for (GLuint shader : stages) {
        glDeleteShader(shader);  // the linked program keeps what it needs
    }
    return ok;
}

void ShaderProgram::release() {
    if (_program != 0) {
        glDeleteProgram(_program);
        _program = 0;
    }
    _uniforms.clear();
}

GLint ShaderProgram::uniform(const char* name) {
    auto found = _uniforms.find(name);
    if (found != _uniforms.end()) {
        return found->second;
    }
    GLint location = glGetUniformLocation(_program, name);
    _uniforms.emplace(name, location);
    return location;
}

void ShaderProgram::use() const { glUseProgram(_program); }

}  // namespace nb::viewer::render
