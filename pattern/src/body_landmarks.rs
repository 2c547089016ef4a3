//! Where the templates' body stands, in the templates' frame (cm, y up): the heights that
//! length words ("knee-length") aim at, and the anchors a predicted garment is placed by.
//!
//! The body is `drape`'s: GarmentCode's average body scaled to 163.4 cm, feet at y = −112 (a
//! test there checks both). Landmark heights above the floor are Drillis and Contini's shares
//! of stature (knee 0.285, ankle 0.039, hip 0.530).

/// The body's stature, in cm.
pub const STATURE_CM: f64 = 163.4;

/// The height of the soles, in the templates' frame.
pub const FLOOR_Y: f64 = -112.0;

/// The height of the knee (the middle of the kneecap).
pub const KNEE_Y: f64 = FLOOR_Y + 0.285 * STATURE_CM;

/// The height of the ankle.
pub const ANKLE_Y: f64 = FLOOR_Y + 0.039 * STATURE_CM;

/// The height of the hip joint.
pub const HIP_Y: f64 = FLOOR_Y + 0.530 * STATURE_CM;

/// Mid-thigh, half way from the hip joint to the knee: where a mini skirt ends.
pub const MID_THIGH_Y: f64 = (HIP_Y + KNEE_Y) / 2.0;

/// Mid-calf, half way from the knee to the ankle: where a midi skirt ends.
pub const MID_CALF_Y: f64 = (KNEE_Y + ANKLE_Y) / 2.0;

/// The top of the templates' bodices (their shoulder seams).
pub const SHOULDER_SEAM_Y: f64 = 29.5;

/// The top of the templates' skirts and trousers worn at the waist (−5 to 0 cm).
pub const WAIST_TOP_Y: f64 = -2.5;
