// Loads an installed scenario through the installed libraries and prints what its first demonstration scene
// holds: the data are found in <prefix>/share/plga-bench although this binary lives elsewhere.
#include <iostream>

#include "config/catalog.hpp"
#include "config/scenario.hpp"
#include "core/io.hpp"

int main() {
  const plga::Scenario ripe = plga::Scenario::load(plga::scenarios_dir() / "ripe.yaml", plga::Catalog::standard());
  std::cout << "consumer: " << ripe.name << " from " << plga::share_dir().string() << "\n";
  return ripe.name == "ripe" ? 0 : 1;
}
