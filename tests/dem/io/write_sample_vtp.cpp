// Writes two sample stones (diameters 0.03 m and 0.04 m) to the .vtp given as argument, for the
// pvpython check in check_vtp.py.
#include "dem/World.h"
#include "dem/geometry/SupportScreen.h"
#include "dem/io/ParticleVtk.h"

#include <vtkXMLPolyDataWriter.h>

int main(int argc, char** argv) {
  using namespace ballast::dem;
  if (argc != 2) return 2;
  World w(WorldConfig{}, {Material{}, defaultWallMaterial()});
  w.setPairProperties(0, 0, table3BallastBallast());
  w.setPairProperties(0, 1, table3BallastWall());
  w.addWall({"screen", supportScreen(0.0), 1});
  w.addStone({0.015, {0, 0, 0.0149}, {0.1, 0, 0}, {0, 2.0, 0}, 0});
  w.addStone({0.02, {0.1, 0, 0.0199}, {}, {}, 0});
  w.step(1e-5);
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetFileName(argv[1]);
  writer->SetInputData(particlePolyData(w.particles()));
  return writer->Write() == 1 ? 0 : 1;
}
