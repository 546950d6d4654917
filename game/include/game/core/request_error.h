// A request the library cannot carry out as asked: a count out of range, a folder that holds
// another benchmark, a setting that does not exist. The command line reports it under its option
// (`--seeds: ...`, exit status 2), Python raises ValueError.
#pragma once

#include <stdexcept>
#include <string>

namespace game {

/// what() is `parameter: problem`. parameter names what was asked in the library's terms (a
/// field of the request, snake_case: `seed_base`, `out`; `set planner.KEY` for one setting).
class RequestError : public std::invalid_argument {
 public:
  RequestError(const std::string& parameter, const std::string& problem)
      : std::invalid_argument(parameter + ": " + problem),
        m_parameter(parameter),
        m_problem(problem) {}
  const std::string& Parameter() const { return m_parameter; }
  const std::string& Problem() const { return m_problem; }

 private:
  std::string m_parameter, m_problem;
};

}  // namespace game
