// The KVLCC2 standard manoeuvres through the installed library: load a ship (or particulars)
// file, find the approach revolutions, run the standard set and write its report.
//   standard_set SHIP.yaml OUTPUT_DIR
#include <filesystem>
#include <iostream>

#include "mmgkit/app/report.h"
#include "mmgkit/estimators/estimate.h"
#include "mmgkit/simulate/simulation.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: standard_set SHIP.yaml OUTPUT_DIR\n";
    return 2;
  }
  try {
    using namespace mmgkit;
    const ShipFile ship = LoadShip(argv[1]);  // a particulars file is estimated on the way
    const MmgModel<double> model(ship.ship);
    const double L = ship.ship.particulars.L_pp, U = ship.approach_speed;

    app::RunContext c;
    c.ship = ship.name;
    c.ship_path = ship.path;
    c.file = &ship;
    c.L = L;
    c.B = ship.ship.particulars.B;
    c.max_rudder = ship.ship.particulars.rudder_max;
    c.approach_speed = U;
    const app::Revolutions n = app::ApproachRevolutions(ship, model, U);
    c.n = n.n;
    c.n_source = n.source;
    c.dt = DefaultTimeStep(L, U);
    c.imo =
        SimulationConditions(U, U, "the ship file's approach speed", ship.loading_condition, false);

    const std::vector<app::Run> runs =
        app::SimulateStandardSet(model, Approach{U, c.n, 0}, Integration{c.dt, 0}, c);
    std::filesystem::create_directories(argv[2]);
    app::OutputSet out;
    const ImoOverall overall = app::AddStandardSetOutputs(runs, c, argv[2], out);
    out.Commit();
    std::cout << "35 deg tactical diameter to starboard: "
              << *runs[1].turning->tactical_diameter / L << " L\n"
              << "IMO overall: " << app::ImoOverallText(overall) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "standard_set: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
