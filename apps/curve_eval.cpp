// sightline curve eval FILE: points, derivatives and blending functions of the
// curves of a curve file, as JSON on stdout.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/commands.h"
#include "apps/help.h"
#include "core/input_error.h"
#include "curves/bernstein.h"
#include "curves/cox_de_boor.h"
#include "scene/curve_file.h"

namespace sightline::apps {

namespace {

using core::InputError;

struct EvalOptions {
  std::string file;
  std::vector<double> at;
  int samples = 11;
  int derivatives = 0;
  bool basis = false;
};

std::string number(double value) {
  if (value == 0.0) return "0";  // also -0
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

template <typename Vec>
std::string vector_text(const Vec& v, int dimension) {
  std::string out = "[";
  for (int c = 0; c < dimension; ++c) out += (c ? ", " : "") + number(v[c]);
  return out + "]";
}

std::string list_text(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + number(values[i]);
  return out + "]";
}

std::pair<double, double> domain_of(const scene::AnyCurve& curve) {
  return std::visit(
      [](const auto& c) -> std::pair<double, double> {
        if constexpr (requires { c.knots(); })
          return c.domain();
        else
          return {0.0, 1.0};
      },
      curve);
}

std::string evaluate_entry(const scene::CurveEntry& entry, const EvalOptions& options) {
  const auto [start, end] = domain_of(entry.curve);
  std::vector<double> us;
  if (!options.at.empty()) {
    for (double u : options.at) {
      if (!std::isfinite(u) || u < start || u > end) {
        throw core::InputError("--at: u = " + core::format_number(u) +
                               " lies outside the domain [" + core::format_number(start) + ", " +
                               core::format_number(end) + "]");
      }
      us.push_back(u);
    }
  } else {
    for (int i = 0; i < options.samples; ++i) {
      us.push_back(options.samples == 1       ? start
                   : i + 1 == options.samples ? end
                                              : start + (end - start) * i / (options.samples - 1));
    }
  }
  std::string out = "{\"domain\": [" + number(start) + ", " + number(end) + "], \"samples\": [";
  for (std::size_t i = 0; i < us.size(); ++i) {
    const double u = us[i];
    out += i ? ",\n    " : "\n    ";
    std::visit(
        [&](const auto& c) {
          const auto values = c.derivatives(u, options.derivatives);
          for (const auto& v : values) {
            for (int d = 0; d < entry.dimension; ++d) {
              if (!std::isfinite(v[d])) {
                throw core::InputError(
                    "u = " + core::format_number(u) +
                    ": the curve's value is not finite; its coordinates, knots or "
                    "weights overflow double precision");
              }
            }
          }
          out += "{\"u\": " + number(u) + ", \"point\": " + vector_text(values[0], entry.dimension);
          if (options.derivatives > 0) {
            out += ", \"derivatives\": [";
            for (int k = 1; k <= options.derivatives; ++k) {
              out += (k > 1 ? ", " : "") + vector_text(values[k], entry.dimension);
            }
            out += "]";
          }
          if (options.basis) {
            std::vector<double> basis;
            if constexpr (requires { c.knots(); }) {
              basis = curves::blending_values(c.knots(), u);
            } else {
              basis.resize(c.degree() + 1);
              curves::bernstein_all(u, basis);
            }
            out += ", \"basis\": " + list_text(basis);
          }
          out += "}";
        },
        entry.curve);
  }
  return out + "\n  ]}";
}

}  // namespace

void register_curve(CLI::App& app) {
  auto* curve = app.add_subcommand("curve", "Work with curve files (JSON)");
  curve->require_subcommand(1);
  set_examples(curve, {"sightline curve eval out/bezier.json --at 0,0.5,1",
                       "sightline curve eval out/knot_kinds.json --samples 3"});
  auto options = std::make_shared<EvalOptions>();
  auto* eval = curve->add_subcommand(
      "eval",
      "Evaluate the curves of a curve file and print JSON: domain, points, derivatives, basis");
  eval->add_option("FILE", options->file, "Curve file (JSON)")->required();
  set_examples(eval, {"sightline curve eval out/bezier.json --at 0,0.5,1",
                      "sightline curve eval out/nurbs_circle.json --samples 5 --derivatives 1",
                      "sightline curve eval out/open_basis.json --at 2.5 --basis"});
  auto* at = eval->add_option("--at", options->at, "Parameters u1,u2,... (within the domain)")
                 ->delimiter(',');
  eval->add_option("--samples", options->samples, "N parameters evenly spaced over the domain")
      ->check(CLI::Range(1, 1000000))
      ->excludes(at);
  eval->add_option("--derivatives", options->derivatives, "Also print derivatives 1..K")
      ->check(CLI::Range(0, 64));
  eval->add_flag("--basis", options->basis,
                 "Also print the n+1 blending functions at u (before weights)");
  eval->callback([options] {
    // Evaluate everything before printing anything, so an error prints no
    // partial document.
    const auto entries = scene::read_curve_file(options->file);
    std::string out;
    for (const auto& entry : entries) {
      try {
        out += (out.empty() ? "" : ",\n ") + evaluate_entry(entry, *options);
      } catch (const core::InputError& error) {
        throw error.in(options->file);
      }
    }
    if (entries.size() > 1) out = "[" + out + "]";
    std::cout << out << "\n";
  });
}

}  // namespace sightline::apps
