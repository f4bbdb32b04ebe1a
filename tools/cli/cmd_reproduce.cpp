// `pneuma reproduce`: the front-end of tools/reproduce (reproduce.hpp).
#include <iostream>

#include <boost/program_options.hpp>

#include "commands.hpp"
#include "reproduce.hpp"

namespace po = boost::program_options;

namespace pneuma::cli {

int cmd_reproduce(const Args& args) {
  const char* usage = "usage: pneuma reproduce [--sweep [--outside]] [--out DIR] [--only PATTERN] [--configs DIR] [--jobs N] [--no-plots] [--list]";
  reproduce::Options opt;
  po::options_description o("options");
  o.add_options()("help,h", "show this help")("out,o", po::value<std::string>(&opt.out)->default_value(opt.out),
                                               "output folder (created)")(
      "only", po::value<std::string>(&opt.only)->default_value(opt.only),
      "glob over case names, e.g. 'fig1[01]_*' or '*_servo_*'")(
      "configs", po::value<std::string>(&opt.configs), "folder of the case graphs (default: ./configs/paper, else the source tree's)")(
      "jobs,j", po::value<unsigned>(&opt.jobs)->default_value(0), "threads (0: one per core)")(
      "no-plots", "do not run gnuplot (data and scripts are still written)")("list", "print the case names and exit")(
      "sweep", "beyond the paper: the working HA against conventional over the environment family on the ideal "
               "servo; prints the table, writes DIR/SWEEP.md, DIR/sweep.csv and DIR/sweep.png")(
      "outside", "with --sweep: the 80 cases outside the family instead (stiffer contacts, a lighter surface, a "
                 "compliant servo, a faster surface)");
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(o).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "pneuma reproduce: " << e.what() << "\n" << usage << "\n" << o;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << usage << "\n\nRuns the paper's cases (configs/paper/, one graph per case named\n"
              << "figNN_PLANT[_OBJECT]_CONTROLLER), writes DIR/metrics.csv, DIR/REPORT.md, DIR/data/ and,\n"
              << "with gnuplot (Debian: gnuplot-nox), DIR/FIG_PLANT.png and .svg per figure.\n"
              << "Exit 1 when no case matches, when a case fails to load, or when gnuplot is missing or\n"
              << "fails without --no-plots.\n"
              << "--sweep runs the 440 cases of the family instead (sweep.hpp: linear and eq. 27, fixed and moving,\n"
              << "F_r 0-10 N, K3 5-30 N/mm^3, modulation 0-1 at pi/20-pi/5 rad/s, 1st- and 2nd-order servo).\n\n"
              << o;
    return 0;
  }
  opt.plots = vm.count("no-plots") == 0;
  opt.list = vm.count("list") > 0;
  opt.sweep = vm.count("sweep") > 0;
  opt.outside = vm.count("outside") > 0;
  if (opt.outside && !opt.sweep) {
    std::cerr << "pneuma reproduce: --outside needs --sweep\n" << usage << "\n";
    return 2;
  }
  return reproduce::run(opt);
}

}  // namespace pneuma::cli
