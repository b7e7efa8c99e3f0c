#include "apps/gallery_page.h"

#include <cstdio>

#include "visibility/svg_writer.h"

namespace sightline::apps {

namespace {

using visibility::svg_escaped;  // XML escaping serves HTML text and attributes alike

constexpr const char* kStyle = R"css(
body { font: 15px/1.45 system-ui, sans-serif; margin: 2em auto; max-width: 1200px; padding: 0 1em;
       color: #1d2430; background: #fbfbfa; }
h1 { font-weight: 600; } h2 { margin-top: 2em; border-bottom: 1px solid #d8dce2; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(340px, 1fr)); gap: 1.5em; }
figure { margin: 0; background: #fff; border: 1px solid #e1e4e8; border-radius: 6px; padding: 0.8em; }
figure img { width: 100%; height: auto; display: block; background: #fff; }
figcaption { margin-top: 0.6em; } figcaption b { display: block; }
code { font-size: 12.5px; background: #f1f3f5; padding: 0.15em 0.35em; border-radius: 3px;
       word-break: break-all; }
)css";

}  // namespace

std::string gallery_page(const std::vector<GallerySection>& sections) {
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>sightline gallery</title>\n<style>" +
      std::string(kStyle) +
      "</style>\n</head>\n<body>\n<h1>sightline gallery</h1>\n"
      "<p>Made by <code>sightline demo</code>. Where a picture shows a command, that "
      "command, run in this folder, makes it again; the files a picture was made from are "
      "linked.</p>\n";
  for (const auto& section : sections) {
    html += "<h2>" + svg_escaped(section.title) + "</h2>\n<div class=\"grid\">\n";
    for (const auto& p : section.pictures) {
      html += "<figure>\n<a href=\"" + svg_escaped(p.file) + "\"><img src=\"" +
              svg_escaped(p.file) + "\" alt=\"" + svg_escaped(p.title) +
              "\"></a>\n<figcaption><b>" + svg_escaped(p.title) + "</b>" + svg_escaped(p.caption);
      if (!p.command.empty()) html += "<br><code>" + svg_escaped(p.command) + "</code>";
      if (p.seconds >= 0) {
        char took[48];
        std::snprintf(took, sizeof took, " (%.2f s)", p.seconds);
        html += took;
      }
      if (!p.input.empty())
        html +=
            "<br>reads <a href=\"" + svg_escaped(p.input) + "\">" + svg_escaped(p.input) + "</a>";
      html += "</figcaption>\n</figure>\n";
    }
    html += "</div>\n";
  }
  return html + "</body>\n</html>\n";
}

}  // namespace sightline::apps
