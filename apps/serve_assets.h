// The page of `mmgkit serve` (apps/serve/*), embedded at build time by serve_assets.cmake so an
// installed mmgkit serves it without data files (apps/ internal).
#pragma once

#include <cstddef>

namespace mmgkit::app::cli {

struct ServeAsset {
  const char* name;  // file name in apps/serve/, e.g. "app.js"
  const unsigned char* data;
  std::size_t size;
};
extern const ServeAsset kServeAssets[];
extern const std::size_t kServeAssetCount;

}  // namespace mmgkit::app::cli
