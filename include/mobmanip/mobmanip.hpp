#pragma once
/// \file
/// \brief Umbrella header of libmobmanip, the kinematics library (Eigen only).

#include "mobmanip/analytic_ik.hpp"
#include "mobmanip/angles.hpp"
#include "mobmanip/cartesian_line.hpp"
#include "mobmanip/cartesian_line_search.hpp"
#include "mobmanip/dh.hpp"
#include "mobmanip/icr.hpp"
#include "mobmanip/ik.hpp"
#include "mobmanip/ik_seed_cache.hpp"
#include "mobmanip/joint_chain.hpp"
#include "mobmanip/joint_type.hpp"
#include "mobmanip/odometry.hpp"
#include "mobmanip/paper_arm.hpp"
#include "mobmanip/paper_arm_batch.hpp"
#include "mobmanip/pose_filter.hpp"
#include "mobmanip/rocker_bogie.hpp"
#include "mobmanip/rocker_bogie_geometry.hpp"
#include "mobmanip/rotation.hpp"
#include "mobmanip/seeded_ik.hpp"
#include "mobmanip/stability.hpp"
#include "mobmanip/terramechanics.hpp"
