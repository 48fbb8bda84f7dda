#pragma once
// Errors of the motion layer. Every loader error is a GeometryError with a
// one-line message that names the file and the offending key or value; the CLI
// maps it to exit status 2.
#include <stdexcept>
#include <string>

namespace ltlmp::motion {

class GeometryError : public std::runtime_error {
 public:
  explicit GeometryError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace ltlmp::motion
