#include "asvsim/version.hpp"
namespace asvsim {
const char* versionString() { return "0.1.0"; }
}  // namespace asvsim
