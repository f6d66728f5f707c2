:- module(qgolog_figures_tree,
          [ write_tree_svg/3,           % +Out, +Scale, +Tree
            tree_levels/2,              % +Tree, -Levels
            path_text/2                 % ?Path, ?Text
          ]).

/** <module> The tree of situations as SVG (the paper's Fig. 2)

The tree of library(qgolog/blocks/situation_tree), drawn left to right: S0, then
one column per level, each situation a box with one small bar per block
column showing the degrees of belief (stacked, coloured by quality) and the
main belief's initial under it (green when the goal test holds for that
column).  The plan's path is drawn in red.  Unexpanded situations say how
many moves they allow (`+16`).  Each situation is a group
`<g class="situation" data-path="1-3,1-3">` so a page can make it
clickable.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/figures/svg)).

%!  tree_levels(+Tree, -Levels:list(list)) is det.
%
%   Levels is the list of levels of Tree, each the list of its nodes in
%   depth-first order; level 0 is `[Tree]`.

tree_levels(Tree, Levels) :-
    tree_levels_([Tree], Levels).

tree_levels_([], []) :-
    !.
tree_levels_(Nodes, [Nodes|Levels]) :-
    foldl(append_children, Nodes, [], Next),
    tree_levels_(Next, Levels).

append_children(Node, C0, C) :-
    get_dict(children, Node, Children),
    append(C0, Children, C).

%!  path_text(?Path:list, ?Text:atom) is det.
%
%   Text is Path written as `F-T,F-T` (empty for the root).

path_text(Path, Text) :-
    is_list(Path),
    !,
    maplist([[F,T], A]>>format(atom(A), '~w-~w', [F, T]), Path, As),
    atomic_list_concat(As, ',', Text).
path_text(Path, Text) :-
    (   Text == ''
    ->  Path = []
    ;   atomic_list_concat(Parts, ',', Text),
        maplist([A, [F,T]]>>( atomic_list_concat([FA, TA], '-', A),
                              atom_number(FA, F), atom_number(TA, T) ),
                Parts, Path)
    ).

%!  write_tree_svg(+Out, +Scale, +Tree) is det.
%
%   Write Tree (a situation tree) as a standalone SVG document.

write_tree_svg(Out, Scale, Tree) :-
    tree_levels(Tree, Levels),
    length(Tree.beliefs, N),
    NodeW is max(70, 14 + N*14),
    % 48 px a row: the 20 moves of 5 columns, three levels deep, make a
    % figure of about 760 x 1060, the proportions of a page.
    NodeH = 40, RowH = 48, LevelGap = 110, Top = 102, Left = 34,
    maplist(length, Levels, Counts),
    max_list(Counts, MaxRows),
    length(Levels, NLevels),
    W0 is Left + NLevels * NodeW + (NLevels-1) * LevelGap + 70,
    H is max(Top + MaxRows * RowH + 20, 200),
    Geo = geo(NodeW, NodeH, RowH, LevelGap, Top, Left, MaxRows),
    node_positions(Levels, Geo, Positions),
    maplist(quality_letter, Tree.believed, Seen),
    atomic_list_concat(Seen, ' ', SeenText),
    (   get_dict(goal, Tree, Goal)
    ->  maplist(quality_letter, Goal, GoalLetters),
        atomic_list_concat(GoalLetters, ' ', GoalText),
        format(atom(Title), 'Tree of situations from ~w towards the goal ~w',
               [SeenText, GoalText])
    ;   format(atom(Title), 'Tree of situations from ~w', [SeenText])
    ),
    % wide enough for the title and the legend, also when only the root
    % is expanded
    format(atom(Note), 'Bars: the degrees of columns 1 to ~w, left to right; +k: k more possible moves, not drawn (expand to see them).', [N]),
    atom_length(Title, TL),
    atom_length(Note, NL),
    legend_width(Scale, LW),
    W is max(W0, max(Left + TL * 8.5 + 20, max(Left + NL * 6 + 20, Left + LW + 20))),
    svg_begin(Out, W, H, Title),
    svg_text(Out, Left, 24, ['font-size'=15, 'font-weight'=bold], Title),
    legend(Out, Scale, Left, 46),
    svg_text(Out, Left, 66, ['font-size'=11, fill='#546e7a'], Note),
    % edges first, plan edges last so they lie on top
    forall(( member(P-pos(X, Y), Positions),
             edge_of(P, Positions, PX, PY),
             node_at(Tree, P, Node),
             Node.on_plan \== true ),
           edge(Out, Geo, PX, PY, X, Y, false, Node.action)),
    forall(( member(P-pos(X, Y), Positions),
             edge_of(P, Positions, PX, PY),
             node_at(Tree, P, Node),
             Node.on_plan == true ),
           edge(Out, Geo, PX, PY, X, Y, true, Node.action)),
    % move labels last, so that no edge (the plan's red one in
    % particular) is drawn over a label
    forall(( member(P-pos(X, Y), Positions),
             edge_of(P, Positions, _, _),
             node_at(Tree, P, Node) ),
           edge_label(Out, Geo, X, Y, Node.on_plan, Node.action)),
    forall(member(P-pos(X, Y), Positions),
           ( node_at(Tree, P, Node),
             situation_box(Out, Scale, Geo, X, Y, Node) )),
    svg_end(Out).

%   The width of the legend line, as legend/4 lays it out.
legend_width(Scale, W) :-
    scale_quality_names(Scale, Names),
    foldl([Q, X0, X]>>(atom_length(Q, L), X is X0 + 16 + L*7 + 14), Names, 0, X1),
    W is X1 + 10 + 24 + 6 + 70 + 14 + 120.

legend(Out, Scale, X0, Y) :-
    scale_quality_names(Scale, Names),
    foldl(legend_item(Out, Y), Names, X0-0, X1-_),
    X2 is X1 + 10,
    X3 is X2 + 24,
    svg_line(Out, X2, Y - 4, X3, Y - 4, [stroke='#d62728', 'stroke-width'=3]),
    X4 is X3 + 6,
    svg_text(Out, X4, Y, [], 'the plan'),
    X5 is X4 + 70,
    svg_text(Out, X5, Y, [fill='#2e7d32', 'font-weight'=bold], 'M'),
    X6 is X5 + 14,
    svg_text(Out, X6, Y, [], 'goal degree > 0.5').

legend_item(Out, Y, Q, X0-I, X-I1) :-
    quality_colour(I, C),
    svg_rect(Out, X0, Y - 10, 12, 12, [fill=C]),
    TX is X0 + 16,
    svg_text(Out, TX, Y, [], Q),
    atom_length(Q, L),
    X is TX + L * 7 + 14,
    I1 is I + 1.

node_positions(Levels, Geo, Positions) :-
    Geo = geo(NodeW, _, RowH, LevelGap, Top, Left, MaxRows),
    findall(Path-pos(X, Y),
            ( nth0(L, Levels, Nodes),
              length(Nodes, Rows),
              Offset is (MaxRows - Rows) * RowH / 2,
              nth0(R, Nodes, Node),
              get_dict(path, Node, Path),
              X is Left + L * (NodeW + LevelGap),
              Y is Top + Offset + R * RowH ),
            Positions).

edge_of(Path, Positions, PX, PY) :-
    append(Parent, [_], Path),
    memberchk(Parent-pos(PX, PY), Positions).

node_at(Tree, [], Tree) :-
    !.
node_at(Tree, Path, Node) :-
    append(Parent, [_], Path),
    node_at(Tree, Parent, PNode),
    member(Node, PNode.children),
    Node.path == Path,
    !.

edge(Out, geo(NodeW, NodeH, _, _, _, _, _), PX, PY, X, Y, OnPlan, _Action) :-
    X1 is PX + NodeW, Y1 is PY + NodeH/2,
    Y2 is Y + NodeH/2,
    XM is X1 + (X - X1) * 0.45,
    (   OnPlan == true
    ->  Stroke = '#d62728', SW = 2.5
    ;   Stroke = '#b0bec5', SW = 1
    ),
    format(Out, '<path d="M ~w ~w C ~w ~w, ~w ~w, ~w ~w" fill="none" stroke="~w" stroke-width="~w"/>~n',
           [X1, Y1, XM, Y1, XM, Y2, X, Y2, Stroke, SW]).

%   The move's label left of the situation box, on a white ground.
edge_label(Out, geo(_, NodeH, _, _, _, _, _), X, Y, OnPlan, [F,T]) :-
    Y2 is Y + NodeH/2,
    LX is X - 4, LY is Y2 - 4,
    RX is LX - 26, RY is LY - 10,
    svg_rect(Out, RX, RY, 25, 13, [fill='#ffffff', 'fill-opacity'=0.85]),
    format(atom(Label), '~w\u2192~w', [F, T]),
    (   OnPlan == true
    ->  Attrs = ['text-anchor'=end, 'font-size'=11, fill='#d62728', 'font-weight'=bold]
    ;   Attrs = ['text-anchor'=end, 'font-size'=11, fill='#546e7a']
    ),
    svg_text(Out, LX, LY, Attrs, Label).

situation_box(Out, Scale, geo(NodeW, NodeH, _, _, _, _, _), X, Y, Node) :-
    path_text(Node.path, PT),
    format(Out, '<g class="situation" data-path="~w">~n', [PT]),
    (   Node.on_plan == true
    ->  Stroke = '#d62728', SW = 2.5, Fill = '#fff5f5'
    ;   Stroke = '#90a4ae', SW = 1, Fill = '#ffffff'
    ),
    svg_rect(Out, X, Y, NodeW, NodeH, [fill=Fill, stroke=Stroke,
                                       'stroke-width'=SW, rx=5]),
    length(Node.beliefs, N),
    Pad is (NodeW - N*14 + 4) / 2,
    forall(nth1(I, Node.degrees, Pairs),
           ( BX is X + Pad + (I-1)*14,
             column_bar(Out, Scale, BX, Y + 4, 10, 20, Pairs),
             nth1(I, Node.believed, Q),
             nth1(I, Node.goal_met, Met),
             quality_letter(Q, Letter),
             LX is BX + 5, LY is Y + 36,
             (   Node.path == []
             ->  NY is Y - 4,
                 svg_text(Out, LX, NY, ['text-anchor'=middle, 'font-size'=9,
                                        fill='#546e7a'], I)
             ;   true
             ),
             (   Met == true
             ->  A = ['text-anchor'=middle, 'font-size'=11, fill='#2e7d32', 'font-weight'=bold]
             ;   A = ['text-anchor'=middle, 'font-size'=11, fill='#37474f']
             ),
             svg_text(Out, LX, LY, A, Letter) )),
    (   Node.path == []
    ->  SX is X - 4, SY is Y + NodeH/2 + 5,
        svg_text(Out, SX, SY, ['font-weight'=bold, 'text-anchor'=end], 'S0')
    ;   true
    ),
    (   Node.elided > 0
    ->  EX is X + NodeW + 4, EY is Y + NodeH/2 + 4,
        format(atom(E), '+~w', [Node.elided]),
        svg_text(Out, EX, EY, ['font-size'=10, fill='#90a4ae'], E)
    ;   true
    ),
    format(Out, '</g>~n', []).

%   A vertical bar of height H: one segment per quality with its degree,
%   the lowest quality at the bottom.
column_bar(Out, _Scale, X, Y, W, H, Pairs) :-
    svg_rect(Out, X, Y, W, H, [fill='#eceff1']),
    foldl(bar_segment(Out, X, Y, W, H), Pairs, 0-0, _).

bar_segment(Out, X, Y, W, H, _Q-D, I-Acc, I1-Acc1) :-
    I1 is I + 1,
    Acc1 is Acc + D,
    (   D > 0
    ->  quality_colour(I, C),
        SY is Y + H - Acc1*H,
        SH is D*H,
        svg_rect(Out, X, SY, W, SH, [fill=C])
    ;   true
    ).

quality_letter(Q, L) :-
    sub_atom(Q, 0, 1, _, F),
    upcase_atom(F, L).
