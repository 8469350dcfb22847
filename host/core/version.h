#pragma once
// sdm's version: `sdm --version`, and part of every batch item's key (a new version refits).
namespace sdm {

inline constexpr const char* kSdmVersion = "0.1.0";

}  // namespace sdm
