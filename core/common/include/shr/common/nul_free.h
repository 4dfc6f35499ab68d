// Names a user gives (sample ids, paths, labels) travel as C strings to the OS and into error
// lines: a NUL byte would cut a path where the OS reads it (another file than the one named)
// and a message where it is printed, so names with one are refused, whole.
#pragma once

#include <string>

namespace shr {

// "holds a NUL byte: 'NAME'", the name escaped (excerpt.h), when `name` holds one; else "".
std::string nul_problem(const std::string& name);

// `name`, when it holds no NUL byte; otherwise throws std::invalid_argument "WHAT " +
// nul_problem(name).
const std::string& nul_free(const std::string& what, const std::string& name);

}  // namespace shr
