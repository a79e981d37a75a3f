// Files of the current posture: STL and PLY by three.js's exporters, VTU (VTK's XML unstructured grid of
// triangles with the displacement as point data) written here, and the slider values as JSON.

import * as THREE from 'three';
import { STLExporter } from 'three/examples/jsm/exporters/STLExporter.js';
import { PLYExporter } from 'three/examples/jsm/exporters/PLYExporter.js';

function meshOf(positions, faces) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(positions), 3));
  g.setIndex(new THREE.BufferAttribute(faces, 1));
  g.computeVertexNormals();
  return new THREE.Mesh(g);
}

export function stl(positions, faces) {
  const mesh = meshOf(positions, faces);
  mesh.updateMatrixWorld(true);
  return new Blob([new STLExporter().parse(mesh, { binary: true })], { type: 'model/stl' });
}

export function ply(positions, faces) {
  const mesh = meshOf(positions, faces);
  mesh.updateMatrixWorld(true);
  const out = new PLYExporter().parse(mesh, null, { binary: true, littleEndian: true, excludeAttributes: ['color'] });
  return new Blob([out], { type: 'application/octet-stream' });
}

/** VTK XML UnstructuredGrid: float64 points (mm), triangles (type 5), point data u and |u| (mm). */
export function vtu(positions, faces, rest) {
  const n = positions.length / 3;
  const m = faces.length / 3;
  const num = (v) => (Number.isInteger(v) ? v.toFixed(1) : String(v));
  const rows = (arr, width) => {
    const lines = [];
    for (let i = 0; i < arr.length; i += width) lines.push(Array.from(arr.slice(i, i + width), num).join(' '));
    return lines.join('\n');
  };
  const u = new Float64Array(3 * n);
  const mag = new Float64Array(n);
  for (let i = 0; i < 3 * n; i++) u[i] = positions[i] - rest[i];
  for (let i = 0; i < n; i++) mag[i] = Math.hypot(u[3 * i], u[3 * i + 1], u[3 * i + 2]);
  const offsets = Array.from({ length: m }, (_, i) => 3 * (i + 1));
  const text = `<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
  <UnstructuredGrid>
    <Piece NumberOfPoints="${n}" NumberOfCells="${m}">
      <PointData Vectors="displacement" Scalars="displacement_magnitude">
        <DataArray type="Float64" Name="displacement" NumberOfComponents="3" format="ascii">
${rows(u, 3)}
        </DataArray>
        <DataArray type="Float64" Name="displacement_magnitude" format="ascii">
${rows(mag, 1)}
        </DataArray>
      </PointData>
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">
${rows(positions, 3)}
        </DataArray>
      </Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">
${Array.from({ length: m }, (_, i) => `${faces[3 * i]} ${faces[3 * i + 1]} ${faces[3 * i + 2]}`).join('\n')}
        </DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">
${offsets.join('\n')}
        </DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">
${Array(m).fill('5').join('\n')}
        </DataArray>
      </Cells>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
`;
  return new Blob([text], { type: 'application/xml' });
}

export function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => {
    URL.revokeObjectURL(a.href);
    a.remove();
  }, 1000);
}
