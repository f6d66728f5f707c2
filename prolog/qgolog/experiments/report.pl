:- module(qgolog_experiment_report,
          [ success_report/3,           % +Format, +Result, +Stream
            granularity_report/3,       % +Format, +Results, +Stream
            result_json/2,              % +Result, -Dict
            success_svg/2,              % +Result, +Stream
            granularity_svg/2,          % +Results, +Stream
            exact_text/2                % +Rational, -Text
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Printing experiment results: text, JSON, CSV and SVG

Results are the dicts of qgolog_experiment_success:success_experiment/3 (exact
rationals).  Text and CSV print decimals; JSON gives every figure as
`{"value": Float, "exact": "N/D"}`; the SVG writers draw a bar chart of
one result (overall figures and per-column achievement) and a line chart
of a list of results against the width of the qualities.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/figures/svg)).

%!  success_report(+Format, +Result:dict, +Stream) is det.
%
%   Print one result; Format is `text`, `json` or `csv`.

success_report(text, Result, Out) :-
    !,
    setting_lines(Result, Out),
    format(Out, "~n  ~w~t~46|~w~t~12+  ~w~n", ['Figure', 'Value', 'Exact']),
    forall(figure_row(Result, Label, Value),
           figure_line(Out, Label, Value)).
success_report(json, Result, Out) :-
    !,
    result_json(Result, Dict),
    json_write_dict(Out, Dict, [width(0)]),
    nl(Out).
success_report(csv, Result, Out) :-
    !,
    csv_header(Result.setting.columns, Out),
    csv_row(Result, Out).
success_report(Format, _, _) :-
    must_be(oneof([text, json, csv]), Format).

%!  granularity_report(+Format, +Results:list(dict), +Stream) is det.
%
%   Print the results of one experiment per width: a table (`text`),
%   a JSON list or CSV rows.

granularity_report(text, Results, Out) :-
    !,
    Results = [First|_],
    S = First.setting,
    format(Out, "Granularity: ~w columns, counts 0..~w, ~w model, ~w planner, goals: ~w.~n~n",
           [S.columns, S.max, S.model, S.planner, S.goals]),
    format(Out, "  ~w~t~9|~w~t~10+~w~t~10+~w~t~10+~w~t~10+~w~t~10+~w~t~10+~w~t~10+~w~n",
           ['Width', 'Quals', 'All', 'Cols', 'Reached', 'Failed', 'Bound', 'Length', 'Seconds']),
    forall(member(R, Results), granularity_line(Out, R)),
    format(Out, "~nAll: all columns achieved; Cols: mean per-column achievement; Reached: the plan reaches the believed goal;~n", []),
    format(Out, "Failed: some move failed; Bound: goal achievable with full knowledge; Length: mean plan length.~n", []).
granularity_report(json, Results, Out) :-
    !,
    maplist(result_json, Results, Dicts),
    json_write_dict(Out, Dicts, [width(0)]),
    nl(Out).
granularity_report(csv, Results, Out) :-
    !,
    Results = [First|_],
    csv_header(First.setting.columns, Out),
    forall(member(R, Results), csv_row(R, Out)).
granularity_report(Format, _, _) :-
    must_be(oneof([text, json, csv]), Format).

setting_lines(Result, Out) :-
    S = Result.setting,
    scale_text(S.scale, ScaleText),
    format(Out, "Experiment success: ~w columns, counts 0..~w, width ~w (~w).~n",
           [S.columns, S.max, S.width, ScaleText]),
    (   S.goals == all
    ->  GoalText = 'all goal vectors'
    ;   format(atom(GoalText), '~w sampled goal vectors (seed ~w)', [S.goals, S.seed])
    ),
    planner_text(Result, PlannerText),
    format(Out, "Model ~w, planner ~w; ~w.~n", [S.model, PlannerText, GoalText]),
    format(Out, "~D (initial, goal) pairs from ~D plans, ~2f s on ~w jobs.~n",
           [Result.pairs, Result.plans, Result.seconds, S.jobs]).

planner_text(Result, Text) :-
    S = Result.setting,
    (   Result.planner_used == S.planner
    ->  Text = S.planner
    ;   format(atom(Text), '~w (as ~w)', [S.planner, Result.planner_used])
    ).

scale_text(Scale, Text) :-
    maplist([q(N, L, H), T]>>(   L =:= H
                             ->  format(atom(T), '~w ~w', [N, L])
                             ;   format(atom(T), '~w ~w-~w', [N, L, H])
                             ),
            Scale.qualities, Ts),
    atomic_list_concat(Ts, ', ', Text).

figure_row(R, 'All columns achieved', R.all).
figure_row(R, Label, F) :-
    nth1(I, R.columns, F),
    format(atom(Label), 'Column ~w achieved', [I]).
figure_row(R, 'Believed goal reached by the plan', R.reached).
figure_row(R, 'At least one move failed', R.failed).
figure_row(R, 'Full-knowledge bound (goal achievable)', R.bound).
figure_row(R, 'Mean plan length (moves)', R.plan_length).
figure_row(R, 'Mean failed moves', R.failed_moves).

figure_line(Out, Label, Value) :-
    exact_text(Value, Exact),
    format(Out, "  ~w~t~46|~6f~t~12+  ~w~n", [Label, Value, Exact]).

granularity_line(Out, R) :-
    S = R.setting,
    length(S.qualities, K),
    sum_list(R.columns, Sum),
    length(R.columns, N),
    Mean is Sum / N,
    format(Out, "  ~w~t~9|~w~t~10+~4f~t~10+~4f~t~10+~4f~t~10+~4f~t~10+~4f~t~10+~3f~t~10+~2f~n",
           [S.width, K, R.all, Mean, R.reached, R.failed, R.bound,
            R.plan_length, R.seconds]).

%!  exact_text(+Rational, -Text:atom) is det.
%
%   "N/D", or "N" for an integer.

exact_text(X, Text) :-
    (   integer(X)
    ->  format(atom(Text), '~w', [X])
    ;   rational(X, N, D),
        format(atom(Text), '~w/~w', [N, D])
    ).

%!  result_json(+Result:dict, -Dict:dict) is det.
%
%   The result with every figure as `_{value:Float, exact:Text}` and
%   the setting as plain JSON values.

result_json(R, Dict) :-
    S = R.setting,
    figure_json(R.all, All),
    maplist(figure_json, R.columns, Cols),
    figure_json(R.reached, Reached),
    figure_json(R.failed, Failed),
    figure_json(R.bound, Bound),
    figure_json(R.plan_length, Length),
    figure_json(R.failed_moves, FMoves),
    Dict = _{setting:_{columns:S.columns, max:S.max, width:S.width,
                       qualities:S.qualities, goals:S.goals, seed:S.seed,
                       jobs:S.jobs, model:S.model, planner:S.planner,
                       planner_used:R.planner_used},
             pairs:R.pairs, plans:R.plans, seconds:R.seconds,
             all:All, columns:Cols, reached:Reached, failed:Failed,
             bound:Bound, plan_length:Length, failed_moves:FMoves}.

figure_json(X, _{value:F, exact:E}) :-
    F is float(X),
    exact_text(X, E).

csv_header(Columns, Out) :-
    numlist(1, Columns, Is),
    maplist([I, A]>>format(atom(A), 'column~w', [I]), Is, ColNames),
    append([[width, qualities, columns, max, model, planner, goals, pairs,
             plans, all], ColNames,
            [reached, failed, bound, plan_length, failed_moves, seconds]],
           Names),
    atomic_list_concat(Names, ',', Line),
    format(Out, "~w~n", [Line]).

csv_row(R, Out) :-
    S = R.setting,
    length(S.qualities, K),
    maplist([X, T]>>format(atom(T), '~6f', [X]), R.columns, ColTexts),
    maplist([X, T]>>format(atom(T), '~6f', [X]),
            [R.reached, R.failed, R.bound, R.plan_length, R.failed_moves],
            Rest),
    format(atom(All), '~6f', [R.all]),
    format(atom(Secs), '~2f', [R.seconds]),
    append([[S.width, K, S.columns, S.max, S.model, S.planner, S.goals,
             R.pairs, R.plans, All], ColTexts, Rest, [Secs]], Cells),
    atomic_list_concat(Cells, ',', Line),
    format(Out, "~w~n", [Line]).

%!  success_svg(+Result:dict, +Stream) is det.
%
%   A bar chart: all columns achieved, each column, believed goal
%   reached, some move failed, full-knowledge bound; fractions 0..1.

success_svg(R, Out) :-
    S = R.setting,
    findall(L-V-C, success_bar(R, L, V, C), Bars),
    length(Bars, NB),
    Left = 60, Top = 50, PlotH = 260, BarW = 44, Gap = 16,
    PlotW is NB * (BarW + Gap) + Gap,
    W is max(700, Left + PlotW + 30),
    H is Top + PlotH + 90,
    format(atom(Title), 'Success over ~D (initial, goal) pairs: ~w columns, 0..~w, width ~w, ~w model, ~w planner',
           [R.pairs, S.columns, S.max, S.width, S.model, S.planner]),
    svg_begin(Out, W, H, Title),
    svg_text(Out, 10, 24, ['font-size'=13, 'font-weight'=bold], Title),
    y_axis(Out, Left, Top, PlotW, PlotH),
    foldl(bar(Out, Left, Top, PlotH, BarW, Gap), Bars, 0, _),
    Bottom is Top + PlotH,
    svg_line(Out, Left, Bottom, Left + PlotW, Bottom, [stroke='#000000']),
    XL is Left + PlotW / 2,
    YL is H - 12,
    svg_text(Out, XL, YL, ['text-anchor'=middle], 'figure'),
    svg_end(Out).

success_bar(R, 'all', R.all, '#4e79a7').
success_bar(R, Label, V, C) :-
    nth1(I, R.columns, V),
    format(atom(Label), 'col ~w', [I]),
    column_colour(I, C).
success_bar(R, 'reached', R.reached, '#59a14f').
success_bar(R, 'failed', R.failed, '#e15759').
success_bar(R, 'bound', R.bound, '#9c755f').

bar(Out, Left, Top, PlotH, BarW, Gap, Label-V-Colour, I, I1) :-
    I1 is I + 1,
    X is Left + Gap + I * (BarW + Gap),
    BH is float(V) * PlotH,
    Y is Top + PlotH - BH,
    svg_rect(Out, X, Y, BarW, BH, [fill=Colour]),
    XM is X + BarW / 2,
    YV is Y - 4,
    format(atom(VT), '~3f', [float(V)]),
    svg_text(Out, XM, YV, ['text-anchor'=middle, 'font-size'=10], VT),
    YT is Top + PlotH + 16,
    svg_text(Out, XM, YT, ['text-anchor'=middle], Label).

y_axis(Out, Left, Top, PlotW, PlotH) :-
    Bottom is Top + PlotH,
    svg_line(Out, Left, Top, Left, Bottom, [stroke='#000000']),
    forall(member(T, [0, 0.25, 0.5, 0.75, 1]),
           ( Y is Bottom - T * PlotH,
             svg_line(Out, Left, Y, Left + PlotW, Y, [stroke='#dddddd']),
             XT is Left - 6,
             YT is Y + 4,
             format(atom(TT), '~2f', [T]),
             svg_text(Out, XT, YT, ['text-anchor'=end, 'font-size'=10], TT)
           )),
    YM is Top + PlotH / 2,
    format(atom(Rot), 'rotate(-90 16 ~w)', [YM]),
    svg_text(Out, 16, YM, ['text-anchor'=middle, transform=Rot],
             'fraction of (initial, goal) pairs').

%!  granularity_svg(+Results:list(dict), +Stream) is det.
%
%   Lines with markers, one per figure, against the width of the
%   qualities (results in the order given).

granularity_svg(Results, Out) :-
    Results = [First|_],
    S = First.setting,
    Left = 60, Top = 50, PlotW = 420, PlotH = 260,
    W is Left + PlotW + 190,
    H is Top + PlotH + 70,
    format(atom(Title), 'Success against the width of the qualities: ~w columns, counts 0..~w, ~w model, ~w planner',
           [S.columns, S.max, S.model, S.planner]),
    svg_begin(Out, W, H, Title),
    svg_text(Out, 10, 24, ['font-size'=13, 'font-weight'=bold], Title),
    y_axis(Out, Left, Top, PlotW, PlotH),
    length(Results, N),
    numlist(1, N, Is),
    maplist(x_position(Left, PlotW, N), Is, Xs),
    Bottom is Top + PlotH,
    svg_line(Out, Left, Bottom, Left + PlotW, Bottom, [stroke='#000000']),
    YT is Bottom + 16,
    forall(nth1(I, Results, R),
           ( nth1(I, Xs, X),
             result_width(R, Width),
             svg_text(Out, X, YT, ['text-anchor'=middle], Width)
           )),
    XL is Left + PlotW / 2,
    YL is Bottom + 40,
    svg_text(Out, XL, YL, ['text-anchor'=middle],
             'width of a quality (counts per quality)'),
    findall(Name-Colour, line_figure(Name, Colour), Figures),
    foldl(figure_line_svg(Out, Results, Xs, Top, PlotH, Left, PlotW),
          Figures, 0, _),
    svg_end(Out).

result_width(R, Width) :-
    Width = R.setting.width.

x_position(Left, PlotW, N, I, X) :-
    (   N =:= 1
    ->  X is Left + PlotW / 2
    ;   X is Left + 30 + (I - 1) * (PlotW - 60) / (N - 1)
    ).

line_figure('all columns achieved',   '#4e79a7').
line_figure('mean column achieved',   '#76b7b2').
line_figure('believed goal reached',  '#59a14f').
line_figure('some move failed',       '#e15759').
line_figure('full-knowledge bound',   '#9c755f').

line_value('all columns achieved', R, R.all).
line_value('mean column achieved', R, V) :-
    sum_list(R.columns, Sum),
    length(R.columns, N),
    V is Sum / N.
line_value('believed goal reached', R, R.reached).
line_value('some move failed', R, R.failed).
line_value('full-knowledge bound', R, R.bound).

figure_line_svg(Out, Results, Xs, Top, PlotH, Left, PlotW, Name-Colour, K, K1) :-
    K1 is K + 1,
    Bottom is Top + PlotH,
    maplist({Name, Bottom, PlotH}/[R, X, X-Y]>>(
                line_value(Name, R, V),
                Y is Bottom - float(V) * PlotH),
            Results, Xs, Points),
    svg_polyline(Out, Points, [stroke=Colour, 'stroke-width'=2]),
    forall(member(X-Y, Points),
           format(Out, '<circle cx="~2f" cy="~2f" r="3.5" fill="~w"/>~n',
                  [float(X), float(Y), Colour])),
    LX is Left + PlotW + 20,
    LY is Top + 10 + K * 20,
    svg_line(Out, LX, LY, LX + 18, LY, [stroke=Colour, 'stroke-width'=2]),
    format(Out, '<circle cx="~2f" cy="~2f" r="3.5" fill="~w"/>~n',
           [float(LX + 9), float(LY), Colour]),
    svg_text(Out, LX + 24, LY + 4, [], Name).
