:- module(qgolog_figures_convert,
          [ svg_converter/1,            % -Tool
            svg_convert/3,              % +SvgFile, +Format, +OutFile
            figure_file_format/2        % +File, -Format
          ]).

/** <module> SVG figures as PNG and PDF, with an installed converter

QGolog writes its figures as SVG itself.  For a paper, PNG and PDF are
made from the SVG by a converter found on the PATH:

  - `rsvg-convert` (Debian package librsvg2-bin), tried first;
  - `inkscape` (Debian package inkscape).

Without either, asking for PNG or PDF is an error that names the
package to install; SVG always works.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(readutil)).

:- multifile prolog:message//1.

%!  svg_converter(-Tool:atom) is semidet.
%
%   Tool (`'rsvg-convert'` or `inkscape`) is installed; fails when
%   neither is.

svg_converter(Tool) :-
    member(Tool, ['rsvg-convert', inkscape]),
    absolute_file_name(path(Tool), _, [access(execute), file_errors(fail)]),
    !.

%!  figure_file_format(+File, -Format) is det.
%
%   Format (`svg`, `png` or `pdf`) from the extension of File.
%
%   @error qgolog(figure_format(File)) for another extension.

figure_file_format(File, Format) :-
    file_name_extension(_, Ext0, File),
    downcase_atom(Ext0, Ext),
    (   memberchk(Ext, [svg, png, pdf])
    ->  Format = Ext
    ;   throw(error(qgolog(figure_format(File)), _))
    ).

%!  svg_convert(+SvgFile, +Format, +OutFile) is det.
%
%   Write OutFile in Format (`png` or `pdf`) from SvgFile.  PNG is drawn
%   at twice the SVG's size, sharp enough for print.
%
%   @error qgolog(no_svg_converter(Format)) when no converter is
%   installed; qgolog(svg_convert_failed(Tool, Status, Message)) when
%   it fails.

svg_convert(Svg, Format, Out) :-
    must_be(oneof([png, pdf]), Format),
    (   svg_converter(Tool)
    ->  true
    ;   throw(error(qgolog(no_svg_converter(Format)), _))
    ),
    converter_args(Tool, Format, Svg, Out, Args),
    process_create(path(Tool), Args,
                   [ stdout(null), stderr(pipe(Err)), process(Pid) ]),
    read_string(Err, _, ErrText),
    close(Err),
    process_wait(Pid, Exit),
    (   Exit == exit(0),
        exists_file(Out)
    ->  true
    ;   split_string(ErrText, "\n", " \t", [First|_]),
        throw(error(qgolog(svg_convert_failed(Tool, Exit, First)), _))
    ).

converter_args('rsvg-convert', png, Svg, Out, ['-z', '2', '-f', png, '-o', Out, Svg]).
converter_args('rsvg-convert', pdf, Svg, Out, ['-f', pdf, '-o', Out, Svg]).
converter_args(inkscape, png, Svg, Out,
               [Svg, '--export-type=png', '--export-dpi=192', ExportFile]) :-
    atom_concat('--export-filename=', Out, ExportFile).
converter_args(inkscape, pdf, Svg, Out, [Svg, '--export-type=pdf', ExportFile]) :-
    atom_concat('--export-filename=', Out, ExportFile).

prolog:message(error(qgolog(no_svg_converter(Format)), _)) -->
    [ 'Cannot write ~w: no SVG converter is installed (install rsvg-convert, Debian package librsvg2-bin, or inkscape), or write .svg.'-[Format] ].
prolog:message(error(qgolog(svg_convert_failed(Tool, Exit, First)), _)) -->
    [ '~w could not convert the figure (~w): ~w'-[Tool, Exit, First] ].
prolog:message(error(qgolog(figure_format(File)), _)) -->
    [ 'Cannot write ~w: a figure is written as .svg, .png or .pdf.'-[File] ].
