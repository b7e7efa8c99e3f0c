#pragma once

#include <string>
#include <vector>

namespace sightline::apps {

// One picture of the demo's gallery page.
struct GalleryPicture {
  std::string file;     // a .svg or .png in the gallery's folder
  std::string title;    // what it is
  std::string caption;  // how it was made
  std::string command;  // the command line that makes it, run in the folder; "" if none
  std::string input;    // the scene or other file the command reads, linked; "" if none
  double seconds = -1;  // how long the command took, or -1 when not timed
};

struct GallerySection {
  std::string title;
  std::vector<GalleryPicture> pictures;
};

// The gallery as one HTML page: every picture with its title, caption and
// command, SVGs shown as SVGs; plain HTML and CSS (it works opened from the
// disk, without a server, a network or a script).
std::string gallery_page(const std::vector<GallerySection>& sections);

}  // namespace sightline::apps
