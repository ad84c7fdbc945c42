// Small helpers shared by the modules' command-line registrations (CLI11).
#ifndef NAVFEAT_COMMON_CLI_UTIL_H_
#define NAVFEAT_COMMON_CLI_UTIL_H_

#include <CLI/CLI.hpp>
#include <string>

namespace navfeat::common {

// Several modules add commands under one group (e.g. `navfeat map render` and
// `navfeat map generate`): returns the group, creating it on first use.
inline CLI::App* GetOrAddGroup(CLI::App& app, const std::string& name,
                               const std::string& description) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == name) return sub;
  }
  CLI::App* group = app.add_subcommand(name, description);
  group->require_subcommand(1);
  return group;
}

}  // namespace navfeat::common

#endif  // NAVFEAT_COMMON_CLI_UTIL_H_
