#pragma once
// VTK point cloud of the stones for ParaView (the file writer lives outside the DEM library).
// Point arrays: id, diameter (m), velocity (m/s), angular_velocity (rad/s), force (N, contact
// forces), torque (N m, contact torques), contact_count.
#include "dem/particle/Particles.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace ballast::dem {

vtkSmartPointer<vtkPolyData> particlePolyData(const Particles& particles);

}  // namespace ballast::dem
