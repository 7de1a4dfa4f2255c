/**
 * Files in and out, safely: input read as strict UTF-8 within limits with one-line errors that say
 * where, and output written atomically (temporary file, fsync, rename) so nothing is lost.
 */
package org.teddyx.io;
