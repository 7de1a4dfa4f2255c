/**
 * {@code ./teddyx COMMAND}: the window, the pipeline's commands (triangulate, inflate, refine,
 * humps, figures, cut, smooth), the haptic ones (feel, paint, devices, falcon), the JNI example and
 * the bench command (the benchmarks themselves are in {@code cli.bench}), with one-line errors and
 * exit status 2 for bad input. The pipeline's commands make figures through
 * {@link org.teddyx.geometry.pipeline.TeddyPipeline}.
 *
 * <p>picocli parses every command from the annotations on its fields, and {@link org.teddyx.cli.Usage}
 * writes its usage from the same annotations. To add a command:
 * <ol>
 * <li>Write a class implementing {@link org.teddyx.cli.Command}, annotated
 * {@code @CommandLine.Command(name = "word", description = "one sentence on what it does")}.</li>
 * <li>Give it a field per option, {@code @Option(names = "--roundness", paramLabel = "N", description = ...)},
 * initialised to its default, and a field per argument, {@code @Parameters(paramLabel = "STROKE", ...)}.
 * A number with a range takes {@code converter = OptionValues.SomeRange.class} (add one beside the
 * others for a new {@link org.teddyx.io.InputLimits} range); a word type (a method, a format) needs
 * nothing when {@link org.teddyx.cli.Main} registers its parse; a required argument or
 * {@code required = true} option says in {@link org.teddyx.cli.WhenMissing} what is missing.
 * Options several commands share come in as a {@code @Mixin}: {@link org.teddyx.cli.ExportArguments}
 * for any command that writes a mesh, {@link org.teddyx.cli.InflationArguments},
 * {@link org.teddyx.cli.FigureEditArguments}.</li>
 * <li>Implement {@code run(out, err)}: the fields are filled when it is called. Throw
 * {@link org.teddyx.cli.UsageException} for a combination of options that is refused; a bad file
 * throws the reader's own exception, which names the file and where.</li>
 * <li>Add it to {@code Main.commands()} and a row to README.md's table (a test checks that every
 * option the table names is parsed).</li>
 * </ol>
 */
package org.teddyx.cli;
