/*
 * JNI glue for org.teddyx.falcon.HDAL: converts Java arguments, calls the C core, converts back.
 * The prototypes come from the header javac generates (-h), so a signature change on the Java
 * side breaks this build instead of failing at run time.
 */
#include <jni.h>

#include "version.h"

#ifdef TEDDYX_HAVE_JNI_HEADERS
#include "org_teddyx_falcon_HDAL.h"
#endif

JNIEXPORT jstring JNICALL Java_org_teddyx_falcon_HDAL_nativeLibraryVersion(JNIEnv *env, jclass cls) {
    (void)cls;
    char buf[160];
    teddyx_describe_library(buf, sizeof buf);
    return (*env)->NewStringUTF(env, buf);
}
