/** TeddyX: a closed 2D stroke to a smooth 3D figure, felt and sculpted with a haptic device. */
package org.teddyx;
