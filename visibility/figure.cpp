#include "visibility/figure.h"

namespace sightline::visibility {

double label_width(const Label& label) {
  // Sans-serif fonts average about 0.56 em per character.
  return 0.56 * label.size * static_cast<double>(label.text.size()) +
         0.56 * 0.72 * label.size * static_cast<double>(label.subscript.size());
}

}  // namespace sightline::visibility
