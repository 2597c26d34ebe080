#pragma once

#include <string>

#include "reference/vec3.h"
#include "reference/volume.h"

namespace erp {

// The six sides a volume is viewed from (--view).
enum class Side { kAnterior, kPosterior, kLeft, kRight, kSuperior, kInferior };

// Throws InputError naming the accepted sides.
Side parse_side(const std::string& name);
const char* side_name(Side side);

// The patient's axes as unit directions in a volume's physical index space (index times
// spacing, where views are given). `mirrored` says that space is a mirror image of the patient
// (the orientation's determinant is negative, as for LAS or LPS storage), so an image drawn
// right-handed in it would show the patient's left on the wrong side.
struct PatientAxes {
  Vec3 right, anterior, superior;
  bool mirrored = false;
};

// From the volume's orientation; without one, by its axes: -z anterior, -y superior and +x the
// patient's left, so that the anterior view is the -z view erp has always used.
PatientAxes patient_axes(const Volume& volume);

// Looking at the patient from `side`: the unit direction from the volume's centre towards the
// eye, and the up vector (superior for the four sides around the body, anterior from above and
// from below, as axial images are read).
struct SideView {
  Vec3 toward_eye, up;
};
SideView side_view(const PatientAxes& axes, Side side);

}  // namespace erp
