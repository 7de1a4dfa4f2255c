/**
 * Robust orientation, in-circle and diametral-circle predicates (Shewchuk's floating-point filter
 * with exact expansion arithmetic behind it), and the segment tests built on them. Every decision
 * of the 2D pipeline goes through here; no algorithm uses an epsilon of its own.
 */
package org.teddyx.geometry.predicates;
