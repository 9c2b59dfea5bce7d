// Placeholder translation unit so that gouge_stats has an object file before its estimators land.
#include <gouge/version.hpp>
namespace gouge::stats {
const char* library_version() noexcept { return gouge::version; }
}  // namespace gouge::stats
