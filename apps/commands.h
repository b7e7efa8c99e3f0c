#pragma once

namespace CLI {
class App;
}

namespace sightline::apps {

// Each subcommand lives in its own .cpp and registers itself on the program.
void register_demo(CLI::App& app);
void register_curve(CLI::App& app);
void register_plot(CLI::App& app);
void register_tessellate(CLI::App& app);
void register_hlr(CLI::App& app);
void register_fractal(CLI::App& app);
void register_render(CLI::App& app);
void register_hillshade(CLI::App& app);

}  // namespace sightline::apps
