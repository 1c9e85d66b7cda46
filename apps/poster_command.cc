// `mmgkit poster SHIP -o poster.pdf|poster.svg`: the wheelhouse poster after IMO A.601(15)
// (poster.h; docs/poster.md).
#include "poster_command.h"

#include <iostream>

#include "cli.h"
#include "poster.h"

namespace mmgkit::app::cli {

int PosterCommand(const std::vector<std::string>& args) {
  po::options_description o(
      "mmgkit poster SHIP -o FILE [options]\nthe wheelhouse poster and pilot card after IMO "
      "A.601(15): turning circles at sea speed and slow ahead in deep and shallow water "
      "(h/d 1.2), crash stop and stop engine, the speed table, the 10/10 zig-zag and the "
      "thrusters, on one A3 landscape page; PDF or SVG by the file's extension",
      HelpWidth(), HelpWidth() / 2);
  auto add = o.add_options();
  add("help,h", "show this help");
  add("ship", po::value<std::string>(), "ship file or bundled ship");
  add("output,o", po::value<std::string>(), "the poster: FILE.pdf or FILE.svg");
  add("json", po::value<std::string>(), "also write the poster's numbers as JSON ('-' = stdout)");
  // The poster's conditions are its own (calm, deep and h/d 1.2): the disturbance options of
  // SimulationOptions are refused below.
  o.add(SimulationOptions());
  const auto parsed = ParseOrHelp(args, o, "ship");
  if (!parsed) return 0;
  const po::variables_map& vm = *parsed;
  if (!vm.count("output")) throw UsageError("missing -o FILE (FILE.pdf or FILE.svg)");
  const std::string path = vm["output"].as<std::string>();
  PosterFormat(path);  // refuse a bad extension before the simulations
  for (const char* option :
       {"depth", "current", "wind", "wave-height", "wave-spectrum", "gusts", "stopped-shaft"})
    if (vm.count(option))
      throw UsageError(std::string("--") + option +
                       ": the poster's data are for calm deep water and its own shallow depth "
                       "(h/d 1.2), as IMO A.601(15) asks; run the manoeuvre commands for other "
                       "conditions");
  const Setup s = Prepare(vm);
  const PosterData data = BuildPoster(s);
  // Both files together, all or nothing.
  OutputSet out;
  out.Add(path, RenderPoster(data, PosterFormat(path)));
  const nlohmann::json j = PosterJson(data);
  const bool json_to_stdout = vm.count("json") && vm["json"].as<std::string>() == "-";
  if (vm.count("json") && !json_to_stdout) out.Add(vm["json"].as<std::string>(), Dump(j));
  out.Commit();
  if (Capture* c = CurrentCapture()) {
    c->summary = j;
  } else if (json_to_stdout) {
    std::cout << Dump(j);
  } else {
    std::cout << "wrote " << path << " (" << data.ship << ", A3 landscape)\n";
  }
  return 0;
}

}  // namespace mmgkit::app::cli
