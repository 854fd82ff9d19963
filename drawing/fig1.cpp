#include "drawing/fig1.h"

#include "io/atomic_file.h"
#include "render/figures/figure.h"

namespace drawing {

std::vector<std::string> writeFig1(const robot::Model& model, const std::vector<Eigen::VectorXd>& qs,
                                   const std::string& out_dir) {
  std::vector<std::string> captions;
  for (const Eigen::VectorXd& q : qs) captions.push_back("qpos " + robot::formatQpos(q));
  figures::FigureDef def;
  def.sheet.title = "Fig. 1: " + model.name() + " at its test configurations";
  const figures::FigureImages fig = figures::renderFigure(model, qs, captions, def);
  const std::string dir = out_dir.empty() ? "." : out_dir;
  std::vector<std::string> written;
  for (size_t i = 0; i < fig.configuration_pngs.size(); ++i) {
    const std::string path = dir + "/fig1_" + std::to_string(i + 1) + ".png";
    io::writeFileAtomically(path, fig.configuration_pngs[i], io::ExistingPath::Replace);
    written.push_back(path);
  }
  io::writeFileAtomically(dir + "/fig1.png", fig.sheet_png, io::ExistingPath::Replace);
  written.push_back(dir + "/fig1.png");
  io::writeFileAtomically(dir + "/fig1.json", fig.camera_json, io::ExistingPath::Replace);
  written.push_back(dir + "/fig1.json");
  return written;
}

}  // namespace drawing
