#pragma once
// ltlmp.MotionBackend: motion planners written in Python, called by the
// synergistic loop exactly where the C++ backends are (docs/extending.md).
#include <functional>
#include <memory>
#include <string>

#include <ltlmp/motion/backend.hpp>
#include <ltlmp/motion/world.hpp>

#include "common.hpp"

namespace ltlmp::python {

// The C++ side of a Python subclass: plan() takes the GIL, calls the
// subclass's plan(query, time_limit) and checks what it returns.
class PyMotionBackend : public motion::MotionBackend {
 public:
  motion::MotionResult plan(const motion::MotionQuery& query, const motion::StopCondition& stop) override;
  [[nodiscard]] std::string name() const override;
  // Set by ltlmp.plan() before the loop: the queries' world.
  std::shared_ptr<const motion::World> world;
};

}  // namespace ltlmp::python
