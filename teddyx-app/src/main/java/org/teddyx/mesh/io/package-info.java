/** OBJ files: reading with line-numbered errors, writing with normals and the parameters in the header. */
package org.teddyx.mesh.io;
