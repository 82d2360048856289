// Where the `ovoid` command finds the assets the project ships (demo pairs and clips, the head).
#pragma once

#include <string>

namespace ovoid::cli {

/// The folder of the assets the project ships: $OVOID_ASSETS, else the source tree's assets/,
/// else <prefix>/share/ovoid/assets beside the installed binary.
std::string assets_dir();

}  // namespace ovoid::cli
