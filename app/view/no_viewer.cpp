// The viewer's page in a build that had no Node.js (or no `npm ci` in viewer/): none, so that
// `jamsim view` says the viewer was not built instead of writing a page that cannot work.
#include "app/view/viewer_page.hpp"

namespace jamsim {

std::string_view viewer_page() {
  return {};
}

}  // namespace jamsim
