:- module(qgolog_figures_svg,
          [ svg_begin/4,                % +Out, +Width, +Height, +Title
            svg_end/1,                  % +Out
            svg_text/5,                 % +Out, +X, +Y, +Attrs, +Text
            svg_line/6,                 % +Out, +X1, +Y1, +X2, +Y2, +Attrs
            svg_rect/6,                 % +Out, +X, +Y, +W, +H, +Attrs
            svg_polyline/3,             % +Out, +Points, +Attrs
            svg_x_ticks/5,              % +Out, +Left, +Bottom, +Step, +Values
            svg_escaped/2,              % +Text, -Escaped
            quality_colour/2,           % +Index, -Colour
            column_colour/2,            % +Index, -Colour
            quality_label/2,            % +Quality, -Label
            svg_to_file/2               % +File, :Writer
          ]).

/** <module> Small helpers to write SVG with format/3

Every figure writer takes an output stream and writes one standalone SVG
document (`<svg xmlns=...>` with a `<title>`), with text escaped for XML.
Attributes are given as a list `Name=Value`; values are written as they are
after escaping.  Numbers are written with two decimals at most.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(sgml)).

:- meta_predicate svg_to_file(+, 1).

%!  svg_begin(+Out, +Width:number, +Height:number, +Title:text) is det.
%
%   Write the XML declaration, the opening `svg` element with a viewBox,
%   a title, and the shared style.

svg_begin(Out, W, H, Title) :-
    svg_escaped(Title, T),
    format(Out, '<?xml version="1.0" encoding="UTF-8"?>~n', []),
    format(Out, '<svg xmlns="http://www.w3.org/2000/svg" width="~w" height="~w" viewBox="0 0 ~w ~w" font-family="Helvetica, Arial, sans-serif" font-size="12">~n',
           [W, H, W, H]),
    format(Out, '<title>~w</title>~n', [T]),
    format(Out, '<rect x="0" y="0" width="~w" height="~w" fill="#ffffff"/>~n', [W, H]).

%!  svg_end(+Out) is det.

svg_end(Out) :-
    format(Out, '</svg>~n', []).

%!  svg_text(+Out, +X, +Y, +Attrs:list, +Text) is det.

svg_text(Out, X, Y, Attrs, Text) :-
    svg_escaped(Text, T),
    num(X, A),
    num(Y, B),
    format(Out, '<text x="~w" y="~w"', [A, B]),
    write_attrs(Out, Attrs),
    format(Out, '>~w</text>~n', [T]).

%!  svg_line(+Out, +X1, +Y1, +X2, +Y2, +Attrs:list) is det.

svg_line(Out, X1, Y1, X2, Y2, Attrs) :-
    maplist(num, [X1, Y1, X2, Y2], [A, B, C, D]),
    format(Out, '<line x1="~w" y1="~w" x2="~w" y2="~w"', [A, B, C, D]),
    write_attrs(Out, Attrs),
    format(Out, '/>~n', []).

%!  svg_x_ticks(+Out, +Left, +Bottom, +Step, +Values:list(number)) is det.
%
%   A tick and its label under the x axis at Bottom for each value V,
%   at x = Left + V * Step.

svg_x_ticks(Out, Left, Bottom, Step, Values) :-
    forall(member(V, Values),
           ( X is Left + V * Step,
             Y1 is Bottom + 5,
             svg_line(Out, X, Bottom, X, Y1, [stroke='#333333']),
             TY is Bottom + 18,
             svg_text(Out, X, TY, ['text-anchor'=middle], V) )).

%!  svg_rect(+Out, +X, +Y, +W, +H, +Attrs:list) is det.

svg_rect(Out, X, Y, W, H, Attrs) :-
    maplist(num, [X, Y, W, H], [A, B, C, D]),
    format(Out, '<rect x="~w" y="~w" width="~w" height="~w"', [A, B, C, D]),
    write_attrs(Out, Attrs),
    format(Out, '/>~n', []).

%!  svg_polyline(+Out, +Points:list, +Attrs:list) is det.
%
%   Points is a list of `X-Y`.

svg_polyline(Out, Points, Attrs) :-
    maplist([X-Y, S]>>(num(X, A), num(Y, B), format(atom(S), '~w,~w', [A, B])),
            Points, Ss),
    atomic_list_concat(Ss, ' ', P),
    format(Out, '<polyline points="~w" fill="none"', [P]),
    write_attrs(Out, Attrs),
    format(Out, '/>~n', []).

write_attrs(Out, Attrs) :-
    forall(member(Name=Value, Attrs),
           ( num_or_text(Value, V),
             format(Out, ' ~w="~w"', [Name, V]) )).

num_or_text(V, T) :-
    (   number(V)
    ->  num(V, T)
    ;   svg_escaped(V, T)
    ).

num(X, A) :-
    (   integer(X)
    ->  A = X
    ;   Y is round(float(X)*100)/100,
        (   Y =:= truncate(Y)
        ->  A is truncate(Y)
        ;   format(atom(A), '~2f', [Y])
        )
    ).

%!  svg_escaped(+Text, -Escaped:atom) is det.
%
%   Text (atom, string, number or code list) with `<`, `&`, `>` and
%   quotes written as XML entities, non-ASCII as character references.

svg_escaped(Text, Escaped) :-
    (   is_list(Text)
    ->  atom_codes(A, Text)
    ;   must_be(atomic, Text),
        format(atom(A), '~w', [Text])
    ),
    xml_quote_attribute(A, Escaped, ascii).

%!  quality_colour(+Index:nonneg, -Colour:atom) is det.
%
%   The colour of the quality with 0-based Index on its scale.

quality_colour(I, C) :-
    Cs = ['#9e9e9e', '#4e79a7', '#f28e2b', '#59a14f', '#b07aa1',
          '#76b7b2', '#edc948', '#ff9da7', '#9c755f', '#e15759'],
    length(Cs, N),
    J is I mod N,
    nth0(J, Cs, C).

%!  column_colour(+Index:positive_integer, -Colour:atom) is det.
%
%   The colour of column Index (from 1) in plots with one line a column.

column_colour(I, C) :-
    Cs = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e',
          '#17becf', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22'],
    length(Cs, N),
    J is (I - 1) mod N,
    nth0(J, Cs, C).

%!  quality_label(+Quality:atom, -Label:atom) is det.
%
%   The quality's name with a capital first letter, as in the paper.

quality_label(Q, L) :-
    sub_atom(Q, 0, 1, _, First),
    sub_atom(Q, 1, _, 0, Rest),
    upcase_atom(First, Up),
    atom_concat(Up, Rest, L).

%!  svg_to_file(+File, :Writer) is det.
%
%   Call `call(Writer, Out)` with Out a UTF-8 stream on File.

svg_to_file(File, Writer) :-
    setup_call_cleanup(open(File, write, Out, [encoding(utf8)]),
                       call(Writer, Out),
                       close(Out)).
