#include "core/model/smpl_skeleton.h"

namespace kosei {

// Source: the mean-shape offsets table published in the MIT-licensed EDGE code
// (Stanford-TML/EDGE, vis.py, `smpl_offsets` and `smpl_parents`); the same numbers appear in
// other SMPL-to-BVH converters. Numbers only: the SMPL body model itself is not included.
// Names as the shared data's smpl24_offsets.json spells them (tests/core/model check the table
// against that file).
const std::array<SmplJoint, kSmplJointCount> kSmplJoints = {{
    {"pelvis", -1, {0.0, 0.0, 0.0}},
    {"l_hip", 0, {0.05858135, -0.08228004, -0.01766408}},
    {"r_hip", 0, {-0.06030973, -0.09051332, -0.01354254}},
    {"spine1", 0, {0.00443945, 0.12440352, -0.03838522}},
    {"l_knee", 1, {0.04345142, -0.38646945, 0.008037}},
    {"r_knee", 2, {-0.04325663, -0.38368791, -0.00484304}},
    {"spine2", 3, {0.00448844, 0.1379564, 0.02682033}},
    {"l_ankle", 4, {-0.01479032, -0.42687458, -0.037428}},
    {"r_ankle", 5, {0.01905555, -0.4200455, -0.03456167}},
    {"spine3", 6, {-0.00226458, 0.05603239, 0.00285505}},
    {"l_foot", 7, {0.04105436, -0.06028581, 0.12204243}},
    {"r_foot", 8, {-0.03483987, -0.06210566, 0.13032329}},
    {"neck", 9, {-0.0133902, 0.21163553, -0.03346758}},
    {"l_collar", 9, {0.07170245, 0.11399969, -0.01889817}},
    {"r_collar", 9, {-0.08295366, 0.11247234, -0.02370739}},
    {"head", 12, {0.01011321, 0.08893734, 0.05040987}},
    {"l_shoulder", 13, {0.12292141, 0.04520509, -0.019046}},
    {"r_shoulder", 14, {-0.11322832, 0.04685326, -0.00847207}},
    {"l_elbow", 16, {0.2553319, -0.01564902, -0.02294649}},
    {"r_elbow", 17, {-0.26012748, -0.01436928, -0.03126873}},
    {"l_wrist", 18, {0.26570925, 0.01269811, -0.00737473}},
    {"r_wrist", 19, {-0.26910836, 0.00679372, -0.00602676}},
    {"l_hand", 20, {0.08669055, -0.01063603, -0.01559429}},
    {"r_hand", 21, {-0.0887537, -0.00865157, -0.01010708}},
}};

Skeleton smpl_skeleton() {
  using C = Channel;
  Skeleton s;
  for (const SmplJoint& j : kSmplJoints)
    s.add_joint(j.name, j.parent, Vec3(j.offset[0], j.offset[1], j.offset[2]),
                j.parent < 0 ? std::vector<C>{C::Xposition, C::Yposition, C::Zposition,
                                              C::Zrotation, C::Xrotation, C::Yrotation}
                             : std::vector<C>{C::Zrotation, C::Xrotation, C::Yrotation});
  return s;
}

}  // namespace kosei
