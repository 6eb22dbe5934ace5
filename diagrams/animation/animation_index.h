#pragma once

#include <string>
#include <vector>

namespace iac {

/// One HTML page that links the animations of many runs (AnimationPage), each shown by
/// its SVG still (AnimationStill) and title. Self-contained like the pages it links to.
class AnimationIndex {
 public:
  /// One run: its title and the addresses of its page and still, relative to the index.
  struct Entry {
    std::string title;
    std::string page_href;   ///< e.g. "fig2.html"
    std::string still_href;  ///< e.g. "fig2.svg"
  };

  /// The index page titled `heading`, one linked still per entry in the given order.
  static std::string Html(const std::string& heading, const std::vector<Entry>& entries);
  /// Writes Html(heading, entries) to `path`; throws std::runtime_error naming it if it
  /// cannot.
  static void Write(const std::string& heading, const std::vector<Entry>& entries,
                    const std::string& path);
};

}  // namespace iac
