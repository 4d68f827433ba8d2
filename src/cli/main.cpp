// meshq: report, compute, export and picture the surface-geometry quantities of a mesh.
// Command-line parsing (CLI11) and the single place where failures become one line on stderr and
// an exit status; the commands themselves live in *_command(s).cpp.

#include "cli_errors.h"
#include "colour_map.h"
#include "commands.h"
#include "name_suggestion.h"
#include "text_format.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <new>

namespace meshq {
namespace cli {

namespace {

void parseSize(const std::string& text, int& width, int& height) {
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || (x != 'x' && x != 'X') ||
      width < 64 || height < 64 || width > 4096 || height > 4096) {
    throw UsageError("--size " + text + ": expected WIDTHxHEIGHT with 64 to 4096 pixels each, e.g. 800x600");
  }
}

// --view AZ,EL: finite degrees, the elevation within [-90, 90] (±90 is drawn from ±89°, where the
// up axis still gives the picture a direction).
ViewDirection parseView(const std::vector<double>& view) {
  ViewDirection direction;
  const std::string text = formatted("--view %g,%g", view[0], view[1]);
  if (!std::isfinite(view[0]) || !std::isfinite(view[1])) {
    throw UsageError(text + ": the azimuth and elevation must be finite numbers of degrees");
  }
  if (std::fabs(view[1]) > 90.) throw UsageError(text + ": the elevation must be within -90 to 90 degrees");
  direction.azimuthDegrees = view[0];
  direction.elevationDegrees = view[1];
  return direction;
}

UsageError unknownCommand(const std::string& word, const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(command->get_name());
  }
  std::string message = "unknown command '" + word + "'";
  std::string suggestion = closestName(word, names);
  if (!suggestion.empty()) {
    message += " (did you mean " + suggestion + "?)";
  } else if (word.find('.') != std::string::npos) {
    message += " (to report on a mesh file: meshq info " + word + ")";
  }
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return UsageError(message + "; the commands are " + list + " (see meshq --help)");
}

const char* const kFooter = "Run `meshq <command> --help` for a command's options; docs/CLI.md has the details.";

int runCommandLine(int argc, char** argv) {
  CLI::App app{"meshq " MESHQ_VERSION ": surface geometry quantities of a mesh (geometry-central API).\n"
               "Without a command, prints the surface report for a built-in torus with known exact values.",
               "meshq"};
  app.set_version_flag("--version", "meshq " MESHQ_VERSION);
  app.fallthrough(); // --quiet is accepted after the command too
  app.require_subcommand(0, 1);
  app.footer(kFooter);
  bool quiet = false;
  app.add_flag("--quiet", quiet, "no progress lines and no status messages (errors are still printed)");
  TorusParameters torus;
  CLI::Option* resolution = app.add_option("--resolution", torus.tubeSegments,
                                            "built-in torus: segments around the tube (2x around the axis)")
                                 ->check(CLI::Range(3, 1024))
                                 ->capture_default_str();

  MeshSource mesh;
  auto addMeshArguments = [&](CLI::App* command) {
    command
        ->add_option("mesh", mesh.path, "mesh file: .obj, .ply, .off or .stl; - reads standard input (with --format)")
        ->required();
    command->add_option("--format", mesh.format, "the mesh file's type, instead of the one its extension names")
        ->check(CLI::IsMember(meshFormats()));
    command->add_flag("--manifold", mesh.manifold,
                      "read as a ManifoldSurfaceMesh (fails on non-manifold or non-orientable input)");
  };

  CLI::App* info = app.add_subcommand("info", "surface report for a mesh file: counts, topology, area, "
                                              "Gauss-Bonnet, curvature ranges, timings");
  addMeshArguments(info);

  CLI::App* list = app.add_subcommand("list", "every quantity with its element, value type and definition");
  bool listMarkdown = false;
  list->add_flag("--markdown", listMarkdown, "print the quantity reference page (docs/QUANTITIES.md) instead");

  ComputeOptions compute;
  CLI::App* computeCommand = app.add_subcommand(
      "compute", "compute quantities and write them; the output's extension picks the format:\n"
                 "  .ply  mesh + per-vertex/per-face quantities   .csv  one row per element\n"
                 "  .npy  one quantity as a NumPy array          .json summary statistics\n"
                 "  .mtx  one sparse operator (Matrix Market)");
  addMeshArguments(computeCommand);
  computeCommand->add_option("-q,--quantity", compute.quantities, "quantity names, comma-separated (see meshq list)")
      ->required()
      ->delimiter(',');
  computeCommand->add_option("-o,--output", compute.outputPath, "output file (.ply, .csv, .npy, .json, .mtx)")
      ->required();
  computeCommand->add_flag("--ascii", compute.plyAscii, "write .ply as ascii instead of binary little-endian");
  computeCommand->add_option("--mollify-factor", compute.mollifyFactor,
                             "tuftedLaplacian, tuftedLumpedMassMatrix: intrinsic mollification, relative to the mean "
                             "edge length (default 1e-5; 0: none)");

  RenderOptions render;
  std::string size = "800x600", edges = "auto";
  CLI::App* renderCommand =
      app.add_subcommand("render", "PNG picture of the mesh coloured by a per-vertex or per-face quantity");
  addMeshArguments(renderCommand);
  renderCommand->add_option("-q,--quantity", render.quantity, "a per-vertex or per-face scalar quantity")->required();
  renderCommand->add_option("-o,--output", render.outputPath, "output picture (.png)")->required();
  renderCommand->add_option("--size", size, "picture size WIDTHxHEIGHT")->capture_default_str();
  std::vector<double> view = {render.view.azimuthDegrees, render.view.elevationDegrees};
  CLI::Option* viewOption =
      renderCommand->add_option("--view", view, "camera azimuth,elevation in degrees (azimuth 0 looks from the front)")
      ->delimiter(',')
      ->expected(2)
      ->capture_default_str();
  std::string up = "auto";
  renderCommand->add_option("--up", up, "the axis that points up in the picture; auto: z for meshes tallest along z, "
                                        "else y")
      ->check(CLI::IsMember({"auto", "x", "y", "z"}))
      ->capture_default_str();
  renderCommand->add_option("--edges", edges, "draw the mesh edges: auto (when faces are large enough), on, off")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();

  bool perArea = false, integrated = false;
  CLI::Option* perAreaFlag = renderCommand->add_flag(
      "--per-area", perArea, "divide a per-vertex quantity by vertexDualAreas, a per-face one by faceAreas "
                             "(the default for integrated curvatures)");
  renderCommand->add_flag("--integrated", integrated, "draw integrated curvatures as they are, not per unit area")
      ->excludes(perAreaFlag);
  std::string averageTo = "vertices";
  CLI::Option* averageOption =
      renderCommand->add_option("--average-to", averageTo, "edge, halfedge and corner quantities: average onto")
          ->check(CLI::IsMember({"vertices", "faces"}))
          ->capture_default_str();
  std::vector<double> range;
  renderCommand->add_option("--range", range, "LO,HI: the values the colour map spans (default: 2nd-98th percentile)")
      ->delimiter(',')
      ->expected(2);
  renderCommand->add_option("--colormap", render.colourMap,
                            "auto (diverging coolwarm for signed data, else viridis), viridis, coolwarm, greys")
      ->check(CLI::IsMember(colourMapNames()))
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e); // --help, --version
    if (app.get_subcommands().empty() && dynamic_cast<const CLI::ExtrasError*>(&e)) {
      // A first word that is no command: CLI11 would only say it was "not expected".
      std::vector<std::string> extras = app.remaining();
      if (!extras.empty() && extras.front().rfind("-", 0) != 0) throw unknownCommand(extras.front(), app);
    }
    std::string help = "meshq --help";
    for (const CLI::App* command : app.get_subcommands()) help = "meshq " + command->get_name() + " --help";
    throw UsageError(singleLine(e.what()) + " (see " + help + ")");
  }
  if (resolution->count() > 0 && !app.get_subcommands().empty()) {
    throw UsageError("--resolution sets the built-in torus, which is used only without a command; `meshq " +
                     app.get_subcommands().front()->get_name() + "` reads its mesh from a file");
  }

  if (*info) return runInfo(mesh, quiet);
  if (*list) return runList(listMarkdown);
  if (*computeCommand) {
    compute.mesh = mesh;
    compute.quiet = quiet;
    return runCompute(compute);
  }
  if (*renderCommand) {
    render.mesh = mesh;
    render.quiet = quiet;
    parseSize(size, render.width, render.height);
    render.edges = edges == "on" ? EdgeMode::On : edges == "off" ? EdgeMode::Off : EdgeMode::Auto;
    render.view = parseView(view);
    render.areaMode = perArea ? AreaMode::PerArea : integrated ? AreaMode::Integrated : AreaMode::Default;
    render.averageTo = averageTo == "faces" ? AverageTarget::Faces : AverageTarget::Vertices;
    render.averageToGiven = averageOption->count() > 0;
    if (!range.empty()) {
      render.fixedRange = true;
      render.rangeLow = range[0];
      render.rangeHigh = range[1];
      if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || !(range[0] < range[1])) {
        throw UsageError(formatted("--range %g,%g: expected finite LO < HI", range[0], range[1]));
      }
    }
    render.view.upAxis = up == "auto" ? -1 : up[0] - 'x';
    // Without --view the front is chosen from the mesh; a given azimuth is measured from the default front.
    render.view.frontAxis = viewOption->count() > 0 ? kDefaultFront : kChooseFront;
    return runRender(render);
  }
  return runBuiltinReport(torus, quiet);
}

int reportFailure(const std::string& message, int status) {
  std::cout.flush();
  std::fprintf(stderr, "meshq: error: %s\n", singleLine(message).c_str());
  return status;
}

} // namespace

} // namespace cli
} // namespace meshq

int main(int argc, char** argv) {
  using namespace meshq::cli;
  try {
    return runCommandLine(argc, argv);
  } catch (const UsageError& e) {
    return reportFailure(e.what(), exitUsageError);
  } catch (const std::bad_alloc&) {
    return reportFailure("out of memory", exitRuntimeError);
  } catch (const std::exception& e) {
    return reportFailure(e.what(), exitRuntimeError);
  } catch (...) {
    return reportFailure("unexpected failure", exitRuntimeError);
  }
}
