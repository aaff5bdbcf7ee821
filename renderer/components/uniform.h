#pragma once
// One uniform of a generated shader: its GLSL type, name and (for arrays) size, written once, so
// that the component owning it declares it, looks it up and sets it through the same object.
// -1 marks a uniform the program lacks (its layout leaves it out, or the compiler dropped it as
// unused); glUniform* ignores location -1.
#include <functional>
#include <string>

#include "renderer/gl_functions.h"

namespace volpaint {

// Maps a name to its location in a linked program (a test passes one that records the names).
using UniformLookup = std::function<GLint(const std::string& name)>;

class Uniform {
  public:
    Uniform(std::string type, std::string name, std::string comment = "");

    // "uniform vec3 uVoxel;  // comment\n"; `array_size`, when given, declares name[array_size].
    std::string declaration(const std::string& array_size = "") const;
    void locate(const UniformLookup& at) { location_ = at(name_); }
    const std::string& name() const { return name_; }
    GLint location() const { return location_; }

  private:
    std::string type_, name_, comment_;
    GLint location_ = -1;
};

// The name of one of several numbered uniforms: indexed("uTaps", 2) is "uTaps2".
std::string indexed(const std::string& base, int index);

}  // namespace volpaint
