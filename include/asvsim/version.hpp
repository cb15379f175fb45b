#pragma once
namespace asvsim {
/// The project's version, "MAJOR.MINOR.PATCH".
const char* versionString();
}  // namespace asvsim
