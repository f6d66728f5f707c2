:- module(qgolog_cli_render,
          [ render_table/4,             % +Format, +Number, +Table, +Stream
            table_json/2,               % +Table, -Dict
            cell_text/2,                % +Cell, -Text
            plan_text/2                 % +Pairs, -Text
          ]).

/** <module> Rendering tables as text, Markdown and LaTeX

Tables are the terms of qgolog_blocks_tables: `table(Name, Caption, Header, Rows)`
or `table(Name, Caption, Header, Rows, Result)`, Rows a list of
`row(Label, Cells)`.  The blank cell is ''.  Degrees print as short
decimals (0.25, 0.5, 1); qualities with their names capitalised in
text (as the paper prints `Medium`).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).

%!  render_table(+Format, +Number, +Table, +Stream) is det.
%
%   Print Table with the caption "Table Number." in Format, one of
%   `text`, `markdown`, `latex`; Number `none` prints the caption alone
%   (text).

render_table(Format, Number, Table, Out) :-
    must_be(oneof([text, markdown, latex]), Format),
    table_parts(Table, Caption, Header, Rows),
    first_label(Table, FirstLabel),
    maplist(cell_text, Header, HeaderText),
    maplist(row_text, Rows, RowTexts),
    render(Format, Number, Caption, [FirstLabel|HeaderText], RowTexts, Out).

table_parts(table(_, Caption, Header, Rows), Caption, Header, Rows).
table_parts(table(_, Caption, Header, Rows, _), Caption, Header, Rows).

first_label(table(_, _, _, _), 'Blocks in col.').
first_label(table(_, _, _, _, _), 'Columns').

%   Belief tables carry their header as the row "blocks"; the header
%   line of those is the quality row.
row_text(row(Label, Cells), [LabelText|Texts]) :-
    label_text(Label, LabelText),
    maplist(cell_text, Cells, Texts).

label_text(qualities, 'Qualities') :- !.
label_text(blocks, 'Blocks in col.') :- !.
label_text(Label, Label).

render(text, Number, Caption, Header, Rows, Out) :-
    (   Number == none
    ->  format(Out, "~w~n", [Caption])
    ;   format(Out, "Table ~w. ~w~n", [Number, Caption])
    ),
    belief_layout(Header, Rows, Lines),
    column_widths(Lines, Widths),
    forall(member(Line, Lines), text_line(Out, Widths, Line)),
    nl(Out).
render(markdown, Number, Caption, Header, Rows, Out) :-
    format(Out, "**Table ~w.** ~w~n~n", [Number, Caption]),
    belief_layout(Header, Rows, [H|Body]),
    markdown_line(Out, H),
    length(H, N),
    length(Dashes, N),
    maplist(=('---'), Dashes),
    markdown_line(Out, Dashes),
    forall(member(L, Body), markdown_line(Out, L)),
    nl(Out).
render(latex, Number, Caption, Header, Rows, Out) :-
    belief_layout(Header, Rows, [H|Body]),
    length(H, N),
    N1 is N - 1,
    format(Out, "\\begin{table}[ht]~n\\caption{~w}~n\\label{tab::~w}~n", [Caption, Number]),
    format(Out, "\\begin{tabular}{l*{~w}{c}}~n\\hline\\hline~n", [N1]),
    latex_line(Out, H),
    format(Out, "\\hline~n", []),
    forall(member(L, Body), latex_line(Out, L)),
    format(Out, "\\hline\\hline~n\\end{tabular}~n\\end{table}~n~n", []).

%   A belief table starts with the rows "Qualities" and "Blocks in col.";
%   they become the header.  A run table keeps its column numbers.
belief_layout(_, [Q, B|Rest], [Q, B|Rest]) :-
    Q = ['Qualities'|_],
    !.
belief_layout(Header, Rows, [Header|Rows]).

column_widths(Lines, Widths) :-
    Lines = [First|_],
    length(First, N),
    numlist(1, N, Is),
    maplist(column_width(Lines), Is, Widths).

column_width(Lines, I, W) :-
    aggregate_all(max(L),
                  ( member(Line, Lines),
                    nth1(I, Line, Cell),
                    atom_length(Cell, L)
                  ),
                  W0),
    W is W0 + 2.

text_line(Out, [W|Ws], [Label|Cells]) :-
    format(Out, "~w~t~*|", [Label, W]),
    foldl(text_cell(Out), Ws, Cells, W, _),
    nl(Out).

text_cell(Out, W, Cell, Col0, Col) :-
    Col is Col0 + W,
    format(Out, "~t~w~*|", [Cell, Col]).

markdown_line(Out, Cells) :-
    atomic_list_concat(Cells, ' | ', Line),
    format(Out, "| ~w |~n", [Line]).

latex_line(Out, Cells) :-
    maplist(latex_escape, Cells, Escaped),
    atomic_list_concat(Escaped, ' & ', Line),
    format(Out, "~w \\\\~n", [Line]).

latex_escape(Cell, Escaped) :-
    atomic_list_concat(Parts, '_', Cell),
    atomic_list_concat(Parts, '\\_', Escaped).

%!  cell_text(+Cell, -Text:atom) is det.
%
%   The printed form of a cell: numbers as short decimals, qualities
%   capitalised, the blank cell as ''.

cell_text('', '') :-
    !.
cell_text(Cell, Text) :-
    number(Cell),
    !,
    number_text(Cell, Text).
cell_text(Cell, Cell) :-
    yes_no(Cell),
    !.
cell_text(Cell, Text) :-
    atom(Cell),
    !,
    (   sub_atom(Cell, 0, 1, _, F), char_type(F, lower(U)),
        \+ sub_atom(Cell, _, _, _, '(')
    ->  sub_atom(Cell, 1, _, 0, Rest),
        atom_concat(U, Rest, Text)
    ;   Text = Cell
    ).
cell_text(Cell, Text) :-
    format(atom(Text), '~w', [Cell]).

number_text(N, Text) :-
    (   integer(N)
    ->  atom_number(Text, N)
    ;   F is float(N),
        format(atom(T0), '~3f', [F]),
        trim_zeros(T0, Text)
    ).

trim_zeros(T0, T) :-
    (   sub_atom(T0, B, 1, 0, '0')
    ->  sub_atom(T0, 0, B, _, T1),
        trim_zeros(T1, T)
    ;   sub_atom(T0, B, 1, 0, '.')
    ->  sub_atom(T0, 0, B, _, T)
    ;   T = T0
    ).

yes_no(yes).
yes_no(no).

%!  table_json(+Table, -Dict) is det.
%
%   A table as JSON: name, caption, header, rows (label and cells, blank
%   cells null, degrees as floats), and for a run table its solve result.

table_json(Table, Dict) :-
    table_parts(Table, Caption, Header, Rows),
    arg(1, Table, Name),
    maplist(row_json, Rows, RowDicts),
    maplist(json_cell, Header, HeaderJ),
    Dict0 = _{name:Name, caption:Caption, header:HeaderJ, rows:RowDicts},
    (   Table = table(_, _, _, _, Result)
    ->  Dict = Dict0.put(result, Result)
    ;   Dict = Dict0
    ).

row_json(row(Label, Cells), _{label:Text, cells:JCells}) :-
    label_text(Label, Text),
    maplist(json_cell, Cells, JCells).

json_cell('', null) :-
    !.
json_cell(N, F) :-
    rational(N),
    \+ integer(N),
    !,
    F is float(N).
json_cell(C, C).

%!  plan_text(+Pairs:list, -Text:atom) is det.
%
%   A plan `[[1,2],[1,3]]` as `move(1,2) move(1,3)`.

plan_text(Pairs, Text) :-
    maplist([[F,T], A]>>format(atom(A), 'move(~w,~w)', [F, T]), Pairs, Atoms),
    atomic_list_concat(Atoms, ' ', Text).
