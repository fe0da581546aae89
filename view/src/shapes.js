// impnav's 3-D view (viewer.js): the shapes it draws, obstacles of the scene and the link shapes
// of an arm from a file, as three.js objects.
import * as THREE from 'three';

export const COLOURS = {
  background: 0xf4f5f7,
  link: 0x1f4e8c,
  linkShape: 0x6f93c8,
  closeLink: 0xc8553d,
  joint: 0x0b2545,
  tool: 0x1f77b4,
  pathAhead: 0x9fb9d8,
  pathDone: 0x1f77b4,
  target: 0xd62728,
  start: 0x2ca02c,
  obstacle: 0x8a8f98,
  pair: 0xff7f0e,
  range: 0xb0b4ba,
};

// Obstacles: one builder per shape type; `update(t)` moves the moving ones.

function obstacleMaterial() {
  return new THREE.MeshLambertMaterial({ color: COLOURS.obstacle, transparent: true,
                                         opacity: 0.55, depthWrite: false,
                                         side: THREE.DoubleSide });
}

export function v3(a) { return new THREE.Vector3(a[0], a[1], a.length > 2 ? a[2] : 0); }

export function buildObstacle(o, planar, sceneSize, range) {
  const group = new THREE.Group();
  const mat = obstacleMaterial();
  const edges = new THREE.LineBasicMaterial({ color: 0x5f646b });
  let mesh = null;
  let origin = new THREE.Vector3();
  switch (o.type) {
    case 'sphere': {
      origin = v3(o.center);
      if (planar) {
        mesh = new THREE.Mesh(new THREE.CircleGeometry(o.radius, 64), mat);
        group.add(new THREE.LineLoop(circlePoints(o.radius), edges));
        if (range) {
          const ring = new THREE.LineLoop(circlePoints(o.radius + range),
                                          new THREE.LineDashedMaterial({ color: COLOURS.range,
                                                                         dashSize: range / 4,
                                                                         gapSize: range / 4 }));
          ring.computeLineDistances();
          group.add(ring);
        }
      } else {
        mesh = new THREE.Mesh(new THREE.SphereGeometry(o.radius, 32, 20), mat);
        group.add(new THREE.LineSegments(
          new THREE.WireframeGeometry(new THREE.SphereGeometry(o.radius, 12, 8)),
          new THREE.LineBasicMaterial({ color: 0x6b7078, transparent: true, opacity: 0.35 })));
      }
      break;
    }
    case 'box': {
      origin = v3(o.center);
      const g = new THREE.BoxGeometry(o.size[0], o.size[1], o.size[2]);
      mesh = new THREE.Mesh(g, mat);
      group.add(new THREE.LineSegments(new THREE.EdgesGeometry(g), edges));
      if (o.quaternion) {  // [w, x, y, z]
        const q = o.quaternion;
        group.quaternion.set(q[1], q[2], q[3], q[0]);
      }
      break;
    }
    case 'capsule': {
      const a = v3(o.from), b = v3(o.to);
      origin = a.clone().add(b).multiplyScalar(0.5);
      const len = a.distanceTo(b);
      mesh = new THREE.Mesh(new THREE.CapsuleGeometry(o.radius, len, 8, 24), mat);
      group.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0),
                                          b.clone().sub(a).normalize());
      break;
    }
    case 'cylinder': {
      origin = v3(o.center);
      const g = new THREE.CylinderGeometry(o.radius, o.radius, o.height, 32);
      mesh = new THREE.Mesh(g, mat);
      group.add(new THREE.LineSegments(new THREE.EdgesGeometry(g, 30), edges));
      group.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), v3(o.axis).normalize());
      break;
    }
    case 'plane': {
      origin = v3(o.point);
      const s = 2 * sceneSize;
      const g = new THREE.PlaneGeometry(s, s);
      mesh = new THREE.Mesh(g, new THREE.MeshLambertMaterial({
        color: COLOURS.obstacle, transparent: true, opacity: 0.3, depthWrite: false,
        side: THREE.DoubleSide }));
      group.add(new THREE.LineSegments(new THREE.EdgesGeometry(g), edges));
      group.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), v3(o.normal).normalize());
      break;
    }
    default:
      return null;  // a shape this page does not know: listed in the info box instead
  }
  if (mesh) group.add(mesh);
  group.position.copy(origin);
  const velocity = o.velocity ? v3(o.velocity) : null;
  return {
    object: group,
    update(t) {
      if (velocity) group.position.copy(origin).addScaledVector(velocity, t);
    },
  };
}

function circlePoints(r) {
  const pts = [];
  for (let k = 0; k < 96; ++k) {
    const a = (2 * Math.PI * k) / 96;
    pts.push(new THREE.Vector3(r * Math.cos(a), r * Math.sin(a), 0));
  }
  return new THREE.BufferGeometry().setFromPoints(pts);
}

// A link's collision shape in its body's frame (arms from files); null for a type not known.
export function linkMesh(s, material) {
  let mesh;
  switch (s.type) {
    case 'sphere':
      mesh = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 24, 16), material);
      mesh.position.copy(v3(s.center));
      break;
    case 'capsule': {
      const a = v3(s.from), b = v3(s.to);
      mesh = new THREE.Mesh(new THREE.CapsuleGeometry(s.radius, a.distanceTo(b), 8, 20), material);
      mesh.position.copy(a.clone().add(b).multiplyScalar(0.5));
      mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
      break;
    }
    case 'cylinder':
      mesh = new THREE.Mesh(new THREE.CylinderGeometry(s.radius, s.radius, s.height, 24),
                            material);
      mesh.position.copy(v3(s.center));
      mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), v3(s.axis).normalize());
      break;
    case 'box': {
      mesh = new THREE.Mesh(new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]), material);
      mesh.position.copy(v3(s.center));
      const q = s.quaternion || [1, 0, 0, 0];
      mesh.quaternion.set(q[1], q[2], q[3], q[0]);
      break;
    }
    default:
      return null;
  }
  return mesh;
}

// How far a link shape reaches from its body's origin [m] (for the scene's extent).
export function linkReach(s) {
  switch (s.type) {
    case 'sphere': return v3(s.center).length() + s.radius;
    case 'capsule': return Math.max(v3(s.from).length(), v3(s.to).length()) + s.radius;
    case 'cylinder': return v3(s.center).length() + 0.5 * s.height + s.radius;
    case 'box': return v3(s.center).length() + 0.5 * v3(s.size).length();
    default: return 0;
  }
}
