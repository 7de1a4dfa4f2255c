/**
 * Feeling the figure, as the thesis renders it haptically: ode4j sphere-vs-trimesh collision over chunked,
 * refittable models of the mesh, the {@link org.teddyx.haptics.Collider} that filters the faces'
 * normals and turns contacts into a spring-damper force at 1 kHz, the virtual proxy, and the
 * {@link org.teddyx.haptics.ForceGate} that arms the force only when the device is ready.
 */
package org.teddyx.haptics;
