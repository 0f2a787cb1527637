//! 2-D keypoints of a video (pose estimation: BlazePose in the browser or in Python, OpenPose,
//! Sports2D/Pose2Sim) turned into the planar model's joint angles, for the recording analysis.
//!
//! - [`landmarks`]: BlazePose's 33 landmark names and the six of each side the model reads;
//! - [`series`]: a keypoint time series in image pixels, its JSON form and its CSV form;
//! - [`readers`]: the files recognised by content (sitstand CSV/JSON, OpenPose BODY_25 frames
//!   as JSON lines, `.trc`);
//! - [`camera`]: the side nearer the camera, the camera's roll, the pixel scale and the
//!   camera's obliquity;
//! - [`planar`]: segment angles → sitstand's joint angles as a motion table of the legs set,
//!   with the gaps, the noise and the expected error stated ([`VideoSummary`]);
//! - [`analysis`]: the planar motion through the recording analysis, with the noise's spread;
//! - [`synthetic`]: keypoints with known truth, the model's body filmed by a pinhole camera.
//!
//! The formats are specified in `docs/video.md`; the mapping's assumptions and limits too.

pub mod analysis;
pub mod camera;
pub mod landmarks;
pub mod planar;
pub mod readers;
pub mod series;
pub mod synthetic;

pub use planar::{planar_motion, PlanarMotion, VideoOptions, VideoSummary};
pub use series::{KeypointError, KeypointFrame, KeypointSeries, MAX_KEYPOINT_FRAMES};
