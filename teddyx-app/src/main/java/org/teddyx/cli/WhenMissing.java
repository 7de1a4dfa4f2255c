package org.teddyx.cli;

import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;

/**
 * The one line a required argument or option gets when it is not given ("name the stroke
 * file"), beside its picocli annotation; without it the line is "name " and the argument's label.
 */
@Retention(RetentionPolicy.RUNTIME)
@Target({ElementType.FIELD, ElementType.METHOD})
@interface WhenMissing {
    String value();
}
