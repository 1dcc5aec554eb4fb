// The robot conventions (docs: q = (x, y, z, roll, pitch, yaw, joints...) for a free flyer, with
// R = Rz(yaw) Ry(pitch) Rx(roll)) turned into what a scene graph wants: a base position, a base
// quaternion and one value per joint name.

export function quaternionFromRpy(roll, pitch, yaw) {
  const [cr, sr] = [Math.cos(roll / 2), Math.sin(roll / 2)];
  const [cp, sp] = [Math.cos(pitch / 2), Math.sin(pitch / 2)];
  const [cy, sy] = [Math.cos(yaw / 2), Math.sin(yaw / 2)];
  return {
    x: sr * cp * cy - cr * sp * sy,
    y: cr * sp * cy + sr * cp * sy,
    z: cr * cp * sy - sr * sp * cy,
    w: cr * cp * cy + sr * sp * sy,
  };
}

// q and the joint names in q order (the Dynamic entity's getJointNames). A q longer than the names
// by 6 has a free flyer first.
export function robotPose(q, jointNames) {
  const offset = q.length - jointNames.length;
  if (offset !== 0 && offset !== 6) {
    throw new Error(`q has ${q.length} values for ${jointNames.length} joints`);
  }
  const pose = {position: [0, 0, 0], quaternion: {x: 0, y: 0, z: 0, w: 1}, joints: {}};
  if (offset === 6) {
    pose.position = [q[0], q[1], q[2]];
    pose.quaternion = quaternionFromRpy(q[3], q[4], q[5]);
  }
  jointNames.forEach((name, i) => {
    pose.joints[name] = q[offset + i];
  });
  return pose;
}

// A 4x4 homogeneous matrix (rows) as position and quaternion (Shepperd's method).
export function fromHomogeneous(m) {
  const [r00, r01, r02] = m[0];
  const [r10, r11, r12] = m[1];
  const [r20, r21, r22] = m[2];
  const trace = r00 + r11 + r22;
  let x;
  let y;
  let z;
  let w;
  if (trace > 0) {
    const s = Math.sqrt(trace + 1) * 2;
    [w, x, y, z] = [s / 4, (r21 - r12) / s, (r02 - r20) / s, (r10 - r01) / s];
  } else if (r00 > r11 && r00 > r22) {
    const s = Math.sqrt(1 + r00 - r11 - r22) * 2;
    [w, x, y, z] = [(r21 - r12) / s, s / 4, (r01 + r10) / s, (r02 + r20) / s];
  } else if (r11 > r22) {
    const s = Math.sqrt(1 + r11 - r00 - r22) * 2;
    [w, x, y, z] = [(r02 - r20) / s, (r01 + r10) / s, s / 4, (r12 + r21) / s];
  } else {
    const s = Math.sqrt(1 + r22 - r00 - r11) * 2;
    [w, x, y, z] = [(r10 - r01) / s, (r02 + r20) / s, (r12 + r21) / s, s / 4];
  }
  return {position: [m[0][3], m[1][3], m[2][3]], quaternion: {x, y, z, w}};
}
