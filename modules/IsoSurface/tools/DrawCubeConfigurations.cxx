// Draws C-loops and their hull triangulations for a few configurations, as one SVG, from the
// generated table and the same triangulation code the filter runs: docs/figures/ come from it.
#include "dcisoCubeConfigurationTable.h"
#include "dcisoLoopTriangulation.h"

#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct Panel
{
  unsigned configuration;
  dciso::ConnectednessPair pair;
  std::string caption;
};

struct Point2
{
  double x, y;
};

Point2 Project(const dciso::LocalPoint & p, double ox, double oy, double scale)
{
  // Oblique view: x to the right, y into the page (up and right), z up.
  return { ox + scale * (p[0] + 0.42 * p[1]), oy - scale * (p[2] + 0.28 * p[1]) };
}

std::string Draw(const Panel & panel, double ox, double oy, double scale)
{
  const auto & table = dciso::CubeConfigurationTable::Get(panel.pair);
  const auto & edges = dciso::CubeEdges();
  std::ostringstream svg;
  auto corner = [](int c) { return dciso::LocalPoint{ double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1) }; };
  // Cube edges.
  for (const auto & e : edges)
  {
    const Point2 a = Project(corner(e.corner0), ox, oy, scale), b = Project(corner(e.corner1), ox, oy, scale);
    svg << "<line x1='" << a.x << "' y1='" << a.y << "' x2='" << b.x << "' y2='" << b.y
        << "' stroke='#999' stroke-width='1'/>\n";
  }
  // C-vertices at fixed, asymmetric positions so that the geometry decides the diagonals.
  std::array<dciso::LocalPoint, 12> position;
  for (int e = 0; e < 12; ++e)
  {
    position[e] = corner(edges[e].corner0);
    position[e][edges[e].axis] = 0.3 + 0.4 * std::fmod(0.618 * (e + 1), 1.0);
  }
  std::array<dciso::LoopTriangle, 12> triangles;
  const auto outcome = dciso::TriangulateCube(panel.configuration, table, position.data(), triangles.data());
  for (int t = 0; t < outcome.numberOfTriangles; ++t)
  {
    svg << "<polygon points='";
    for (int k = 0; k < 3; ++k)
    {
      const Point2 q = Project(position[triangles[t][k]], ox, oy, scale);
      svg << q.x << "," << q.y << " ";
    }
    svg << "' fill='#3b7dd8' fill-opacity='0.35' stroke='#1d4f91' stroke-width='0.8'/>\n";
  }
  // C-loops (their C-edges) in red.
  const auto & conf = table[panel.configuration];
  for (int l = 0; l < conf.numberOfLoops; ++l)
  {
    const auto & loop = conf.loops[l];
    for (int i = 0; i < loop.size; ++i)
    {
      const Point2 a = Project(position[loop.edges[i]], ox, oy, scale);
      const Point2 b = Project(position[loop.edges[(i + 1) % loop.size]], ox, oy, scale);
      svg << "<line x1='" << a.x << "' y1='" << a.y << "' x2='" << b.x << "' y2='" << b.y
          << "' stroke='#c0392b' stroke-width='2.2'/>\n";
    }
    for (int i = 0; i < loop.size; ++i)
    {
      const Point2 a = Project(position[loop.edges[i]], ox, oy, scale);
      svg << "<circle cx='" << a.x << "' cy='" << a.y << "' r='3' fill='#c0392b'/>\n";
    }
  }
  // Voxels: inner filled, outer hollow.
  for (int c = 0; c < 8; ++c)
  {
    const Point2 a = Project(corner(c), ox, oy, scale);
    const bool inner = (panel.configuration >> c) & 1u;
    svg << "<circle cx='" << a.x << "' cy='" << a.y << "' r='5' fill='" << (inner ? "#222" : "#fff")
        << "' stroke='#222' stroke-width='1.2'/>\n";
  }
  svg << "<text x='" << ox - 10 << "' y='" << oy + 34 << "' font-family='sans-serif' font-size='12'>" << panel.caption
      << " (" << dciso::ToString(panel.pair) << ")</text>\n";
  svg << "<text x='" << ox - 10 << "' y='" << oy + 50 << "' font-family='sans-serif' font-size='11' fill='#555'>"
      << int(conf.numberOfLoops) << (conf.numberOfLoops == 1 ? " C-loop, " : " C-loops, ") << outcome.numberOfTriangles
      << " triangles" << (conf.tube ? ", tube" : "") << "</text>\n";
  return svg.str();
}
} // namespace

int main()
{
  using P = dciso::ConnectednessPair;
  const std::vector<Panel> panels = {
    { 0x01, P::Pair6_18, "one inner voxel" },         { 0x03, P::Pair6_18, "an inner edge" },
    { 0x17, P::Pair18_6, "four voxels: hexagon" },    { 0x09, P::Pair6_18, "face diagonal, kappa 6" },
    { 0x09, P::Pair18_6, "face diagonal, kappa 18" }, { 0x81, P::Pair18_6, "cube diagonal, 18" },
    { 0x81, P::Pair26_6, "cube diagonal, 26" },       { 0x7E, P::Pair6_26, "outer cube diagonal, 26" },
  };
  const double scale = 120, width = 230, height = 250;
  std::cout << "<svg xmlns='http://www.w3.org/2000/svg' width='" << 4 * width << "' height='" << 2 * height
            << "' viewBox='0 0 " << 4 * width << " " << 2 * height
            << "'>\n<rect width='100%' height='100%' fill='white'/>\n";
  for (std::size_t i = 0; i < panels.size(); ++i)
  {
    const double ox = 30 + width * double(i % 4), oy = 170 + height * double(i / 4);
    std::cout << Draw(panels[i], ox, oy, scale);
  }
  std::cout << "</svg>\n";
  return 0;
}
