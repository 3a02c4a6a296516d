#pragma once
// A drag law from the resolved route's calibration runs (`ballast drag` -> drag.csv, columns
// Re,n,cells_per_diameter,Cd,...): the unresolved route's single-stone Cd(Re) taken from the
// lattice instead of Eq. 7. From the table the rows of the flow index nearest the fluid's are
// used, at the finest cells_per_diameter each Re has; Cd is interpolated linearly in
// (log Re, log Cd); outside the table's Re range Eq. 7 (Schiller-Naumann) is scaled by the nearest
// end's ratio Cd_table / Cd_Eq7, so the Stokes and Newton limits keep their shape.
#include <string>
#include <vector>

#include "coupling/unresolved/forces/LocalFluid.h"

namespace ballast::coupling {

class DragTable {
 public:
  // Throws CaseError naming the file (and line) when it cannot be read, lacks the columns, has no
  // row with a finite positive Re and Cd, or holds one Re twice at the same resolution.
  static DragTable load(const std::string& csvPath, double flowIndex);

  double cd(double re) const;
  // beta of Eq. 6 with this Cd at Re_b of Eq. 8: F_d = 0.125 pi d^2 Cd rho |u_rel| u_rel.
  double beta(const LocalFluid& f, const StoneKinematics& s) const;

  const std::vector<double>& re() const { return re_; }
  double flowIndex() const { return n_; }

 private:
  std::vector<double> re_, cd_;  // ascending Re
  double n_ = 1.0;
};

}  // namespace ballast::coupling
