// Temporary: lets main link until the scenario loader branch is merged (deleted by that merge).
#include "asvsim/scenario/scenario.hpp"
namespace asvsim {
ScenarioError::ScenarioError(std::string file, int line, int column, std::string key_path, std::string what)
    : std::runtime_error(what), file_(std::move(file)), line_(line), column_(column), key_path_(std::move(key_path)) {}
Scenario loadScenario(const std::string& path, const std::vector<std::string>&) { throw ScenarioError(path, 0, 0, "", "loader not merged yet"); }
Scenario parseScenario(const std::string&, const std::string& s, const std::vector<std::string>&) { throw ScenarioError(s, 0, 0, "", "loader not merged yet"); }
}
