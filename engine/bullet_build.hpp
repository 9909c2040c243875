#pragma once
// Which Bullet this build links, without Bullet's headers: written with results and by
// `eros --version`, since physics results differ between versions and precisions.

#include <string>

namespace eros::engine {

/// The Bullet version (e.g. 324 for 3.24).
int bullet_version();
/// Its scalar: "double" or "float".
std::string bullet_precision();

}  // namespace eros::engine
