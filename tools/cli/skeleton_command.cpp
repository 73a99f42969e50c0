// hsig skeleton: obstacles (meshes, 2-D maps, grids) reduced to skeleta that generate their homology, with the
// report of the checks that prove them (hsig::tasks::skeleton).
#include <iostream>

#include "command.hpp"
#include "hsig/tasks/limits.hpp"
#include "hsig/tasks/parse.hpp"
#include "hsig/tasks/skeleton.hpp"

namespace hsig::cli {

namespace {

class SkeletonCommand : public Command {
 public:
  explicit SkeletonCommand(CLI::App& parent) {
    app = parent.add_subcommand("skeleton",
                                "reduce obstacles to skeleta that generate their homology, with the "
                                "report of the checks that prove them");
    app->add_option("INPUT", q_.inputs,
                    "mesh files (OBJ, STL, PLY, OFF, glTF/GLB, ... as assimp reads them), or one 2-D map, grid JSON "
                    "or .time.json")
        ->required();
    workspace_ = app->add_option("--workspace", workspace_text_,
                                 "meshes: the planning box xmin,ymin,zmin,xmax,ymax,zmax (obstacles touching it close "
                                 "through the outside; default: none, each solid alone)");
    app->add_option("--method", q_.method,
                    "meshes: auto (exact voxel route, curve skeleton where its checks fail) | mcf | exact")
        ->capture_default_str();
    resolution_ = app->add_option("--resolution", resolution_text_,
                                  "meshes with --workspace: voxel side (default: longest side / 64)");
    n_ = app->add_option("--N", n_text_, "grids: the skeleton's dimension is D - N (default 2; N = D: points)");
    min_cells_ = app->add_option("--min-obstacle-cells", min_cells_text_,
                                 "2-D maps: smaller obstacles carry no class (default 0: every obstacle does)");
    max_cells_ = app->add_option("--max-skeleton-cells", max_cells_text_,
                                 "bound on the cells of every cubical complex built (default: 48 bytes a cell in half "
                                 "the memory the process can have, at most 2^28; beyond it: exit 2)");
    app->add_option("--json", q_.json_out,
                    "write the skeleton as a chain file (.json), for plan --skeleton (default: none)")
        ->check(kOutputName);
    app->add_option("--ply", q_.polylines_out,
                    "write the skeleton as .ply or .obj polylines (MeshLab; default: none)")
        ->check(kOutputName);
    app->add_option("--report,-o", q_.report_out, "write the report here ('-': standard output, the default)")
        ->check(kOutputName);
    app->footer(kExitStatuses);
  }

  int run(TerminalProgress& progress) override {
    if (workspace_->count()) q_.workspace = tasks::parse_box(workspace_text_, "--workspace");
    if (resolution_->count()) q_.resolution = tasks::parse_number(resolution_text_, "--resolution");
    if (n_->count()) q_.N = static_cast<int>(tasks::parse_integer(n_text_, "--N", 2, 8));
    if (min_cells_->count())
      q_.min_obstacle_cells =
          static_cast<std::size_t>(tasks::parse_integer(min_cells_text_, "--min-obstacle-cells", 0, 1LL << 31));
    q_.max_cells =
        max_cells_->count()
            ? static_cast<std::size_t>(tasks::parse_integer(max_cells_text_, "--max-skeleton-cells", 1, 1LL << 40))
            : tasks::default_skeleton_cells();
    progress.prefix = "hsig skeleton";
    q_.progress = progress.callback();
    const auto r = tasks::skeleton(q_);
    progress.finish();
    tasks::write_skeleton_outputs(q_, r);
    if (r.status != 0) std::cerr << "hsig skeleton: a check failed (see the report's checks); no skeleton written\n";
    return r.status;
  }

 private:
  tasks::SkeletonRequest q_;
  std::string workspace_text_, resolution_text_, n_text_, min_cells_text_, max_cells_text_;
  CLI::Option *workspace_, *resolution_, *n_, *min_cells_, *max_cells_;
};

}  // namespace

std::unique_ptr<Command> skeleton_command(CLI::App& parent) { return std::make_unique<SkeletonCommand>(parent); }

}  // namespace hsig::cli
