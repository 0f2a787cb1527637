//! BlazePose's 33 landmarks (MediaPipe Pose, Bazarevsky et al. 2020, "BlazePose: On-device
//! Real-time Body Pose tracking"), by the names of MediaPipe's `PoseLandmark` in lower case, and
//! the six of each side that the planar model reads.

use crate::recording::coordinates::Side;

/// The 33 landmark names, in BlazePose's order (index = position in this list).
pub const BLAZEPOSE: [&str; 33] = [
    "nose",
    "left_eye_inner",
    "left_eye",
    "left_eye_outer",
    "right_eye_inner",
    "right_eye",
    "right_eye_outer",
    "left_ear",
    "right_ear",
    "mouth_left",
    "mouth_right",
    "left_shoulder",
    "right_shoulder",
    "left_elbow",
    "right_elbow",
    "left_wrist",
    "right_wrist",
    "left_pinky",
    "right_pinky",
    "left_index",
    "right_index",
    "left_thumb",
    "right_thumb",
    "left_hip",
    "right_hip",
    "left_knee",
    "right_knee",
    "left_ankle",
    "right_ankle",
    "left_heel",
    "right_heel",
    "left_foot_index",
    "right_foot_index",
];

/// The points of one side that the planar model reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    Shoulder,
    Hip,
    Knee,
    Ankle,
    Heel,
    Toe,
}

impl Part {
    pub const ALL: [Part; 6] = [
        Part::Shoulder,
        Part::Hip,
        Part::Knee,
        Part::Ankle,
        Part::Heel,
        Part::Toe,
    ];
    /// The four the segment angles need in every frame (the foot's two set the floor line and
    /// the facing direction, from the frames where they are seen).
    pub const CHAIN: [Part; 4] = [Part::Shoulder, Part::Hip, Part::Knee, Part::Ankle];

    pub fn key(self) -> &'static str {
        match self {
            Part::Shoulder => "shoulder",
            Part::Hip => "hip",
            Part::Knee => "knee",
            Part::Ankle => "ankle",
            Part::Heel => "heel",
            Part::Toe => "foot_index",
        }
    }

    /// The BlazePose index of this part on `side`.
    pub fn blazepose_index(self, side: Side) -> usize {
        let left = match self {
            Part::Shoulder => 11,
            Part::Hip => 23,
            Part::Knee => 25,
            Part::Ankle => 27,
            Part::Heel => 29,
            Part::Toe => 31,
        };
        match side {
            Side::Left => left,
            Side::Right => left + 1,
        }
    }

    /// The landmark's name on `side` (`left_hip`).
    pub fn name(self, side: Side) -> &'static str {
        BLAZEPOSE[self.blazepose_index(side)]
    }
}

/// The index of a BlazePose landmark name.
pub fn index_of(name: &str) -> Option<usize> {
    BLAZEPOSE.iter().position(|n| *n == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_name_their_sides_landmarks() {
        assert_eq!(Part::Hip.name(Side::Left), "left_hip");
        assert_eq!(Part::Toe.name(Side::Right), "right_foot_index");
        for p in Part::ALL {
            for s in Side::BOTH {
                assert!(p.name(s).starts_with(s.key()));
                assert!(p.name(s).ends_with(p.key()));
            }
        }
    }
}
