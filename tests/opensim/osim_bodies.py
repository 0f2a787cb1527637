"""Body orientations and the head-arms-trunk centre of mass of an OpenSim model in a state,
shared by the OpenSim checks (check_opensim.py, check_recordings.py) and the fixture writer
(make_recordings.py)."""
import math


def body_pitch(model, state, name):
    """Counter-clockwise rotation about ground Z of a body's x axis (rad)."""
    r = model.getBodySet().get(name).getTransformInGround(state).R()
    return math.atan2(r.get(1, 0), r.get(0, 0))


HAT_EXCLUDE = ("femur", "tibia", "patella", "talus", "calcn", "toes")


def hat_com_lean(model, state):
    """Forward lean (rad) of the direction from the hips' midpoint to the HAT centre of mass."""
    bodies = model.getBodySet()
    mass, cx, cy = 0.0, 0.0, 0.0
    for i in range(bodies.getSize()):
        b = bodies.get(i)
        if b.getName().startswith(HAT_EXCLUDE):
            continue
        p = b.findStationLocationInGround(state, b.getMassCenter())
        mass += b.getMass()
        cx += b.getMass() * p.get(0)
        cy += b.getMass() * p.get(1)
    hr = bodies.get("femur_r").getPositionInGround(state)
    hl = bodies.get("femur_l").getPositionInGround(state)
    dx = cx / mass - 0.5 * (hr.get(0) + hl.get(0))
    dy = cy / mass - 0.5 * (hr.get(1) + hl.get(1))
    return math.atan2(dx, dy)
