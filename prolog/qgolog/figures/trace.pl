:- module(qgolog_figures_trace,
          [ write_trace_svg/3,          % +Out, +Result, +Options
            trace_series/3              % +Result, +Of, -Series
          ]).

/** <module> The belief trace of a plan as SVG

Over the steps of a plan (the `trace` of a solve result, see
docs/INTERFACES.md), one line per column: the degree of belief in the
column's goal quality (`of(goal)`, with the goal test's threshold 0.5
dashed), or the main belief (`of(main)`, qualities on the y axis).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(qgolog/figures/svg)).

%!  trace_series(+Result:dict, +Of:atom, -Series:list) is det.
%
%   Series is `series(Column, Values)` for every column, Values the
%   degree of the column's goal quality (Of = goal) or the index of its
%   main belief in Result's qualities (Of = main) at steps 0, 1, ...
%
%   @error existence_error(trace, Result) when Result has no trace.

trace_series(Result, Of, Series) :-
    must_be(oneof([goal, main]), Of),
    (   get_dict(trace, Result, Trace), Trace \== []
    ->  true
    ;   existence_error(trace, solve_result)
    ),
    Goal = Result.goal,
    length(Goal, N),
    numlist(1, N, Columns),
    result_qualities(Result, Qualities),
    maplist(column_series(Of, Trace, Goal, Qualities), Columns, Series).

column_series(goal, Trace, Goal, _, I, series(I, Values)) :-
    nth1(I, Goal, G),
    maplist(step_goal_degree(I, G), Trace, Values).
column_series(main, Trace, _, Qualities, I, series(I, Values)) :-
    maplist(step_main_index(I, Qualities), Trace, Values).

step_goal_degree(I, G, Step, V) :-
    get_dict(degrees, Step, Degrees),
    nth1(I, Degrees, Ds),
    get_dict(G, Ds, V).

step_main_index(I, Qualities, Step, V) :-
    get_dict(believed, Step, Believed),
    nth1(I, Believed, Q),
    nth0(V, Qualities, Q).

%   The qualities of the scale, in order, from the degree dicts of step 0
%   (their keys) ordered by the degree pattern: we keep the order in which
%   the scale lists them when the result carries it, else standard order.
result_qualities(Result, Qualities) :-
    (   get_dict(qualities, Result, Qualities)
    ->  true
    ;   Result.trace = [Step0|_],
        Step0.degrees = [D|_],
        dict_keys_in_scale_order(D, Qualities)
    ).

dict_keys_in_scale_order(D, Qualities) :-
    dict_pairs(D, _, Pairs),
    pairs_keys(Pairs, Keys),
    Known = [zero, small, medium, large],
    (   subtract(Keys, Known, [])
    ->  include(member_of(Keys), Known, Qualities)
    ;   Qualities = Keys
    ).

member_of(List, X) :-
    memberchk(X, List).

pairs_keys([], []).
pairs_keys([K-_|Ps], [K|Ks]) :-
    pairs_keys(Ps, Ks).

%!  write_trace_svg(+Out, +Result:dict, +Options:list) is det.
%
%   Write the belief trace of Result (a solve result with a trace).
%   Options: of(goal) (default) or of(main); qualities(+Names) the
%   scale's qualities in order (for of(main)).

write_trace_svg(Out, Result0, Options) :-
    option(of(Of), Options, goal),
    (   option(qualities(Qs), Options)
    ->  Result = Result0.put(qualities, Qs)
    ;   Result = Result0
    ),
    trace_series(Result, Of, Series),
    result_qualities(Result, Qualities),
    length(Result.trace, NSteps),
    Steps is NSteps - 1,
    Left = 92, PlotTop = 56, PlotH = 240,
    PlotW = 560,
    Step is PlotW / max(1, Steps),
    W is Left + PlotW + 210,
    H is PlotTop + PlotH + 70,
    Bottom is PlotTop + PlotH,
    (   Of == goal
    ->  Title = 'Degree of belief in each column''s goal quality, step by step',
        YTitle = 'degree of the goal quality',
        YTicks = [0-'0'-'#444444', 0.25-'0.25'-'#444444', 0.5-'0.5'-'#444444',
                  0.75-'0.75'-'#444444', 1-'1'-'#444444'],
        YMax = 1
    ;   Title = 'Main belief of each column, step by step',
        YTitle = 'main belief',
        length(Qualities, NQ),
        YMax is max(1, NQ - 1),
        findall(I-L-C, ( nth0(I, Qualities, Q), quality_label(Q, L),
                         quality_colour(I, C) ), YTicks)
    ),
    svg_begin(Out, W, H, Title),
    svg_text(Out, Left, 28, ['font-size'=15, 'font-weight'=bold], Title),
    forall(member(V-L-C, YTicks),
           ( Y is Bottom - V / YMax * PlotH,
             X1 is Left + PlotW,
             (   Of == goal, V =:= 0.5
             ->  Attrs = [stroke='#555555', 'stroke-dasharray'='5 4']
             ;   Attrs = [stroke='#e0e0e0']
             ),
             svg_line(Out, Left, Y, X1, Y, Attrs),
             LX is Left - 8, LY is Y + 4,
             (   Of == main
             ->  TA = ['text-anchor'=end, fill=C, 'font-weight'=bold]
             ;   TA = ['text-anchor'=end, fill=C]
             ),
             svg_text(Out, LX, LY, TA, L) )),
    RightX is Left + PlotW,
    svg_line(Out, Left, PlotTop, Left, Bottom, [stroke='#333333']),
    svg_line(Out, Left, Bottom, RightX, Bottom, [stroke='#333333']),
    TickEvery is max(1, ceiling(Steps / 20)),
    findall(S, ( between(0, Steps, S), S mod TickEvery =:= 0 ), Ticks),
    svg_x_ticks(Out, Left, Bottom, Step, Ticks),
    XL is Left + PlotW / 2, YL is Bottom + 40,
    svg_text(Out, XL, YL, ['text-anchor'=middle, fill='#333333'], 'step of the plan'),
    YTX = 22, YTY is PlotTop + PlotH / 2,
    format(atom(Rotate), 'rotate(-90 ~w ~w)', [YTX, YTY]),
    svg_text(Out, YTX, YTY, ['text-anchor'=middle, fill='#333333', transform=Rotate], YTitle),
    length(Series, NS),
    % Lines lie exactly on their values; where columns share a value the
    % earlier column is drawn wider below the later ones, so every line
    % stays visible without being shifted off its value.
    forall(member(series(I, Values), Series),
           ( column_colour(I, C),
             Width is 2 + 1.4 * (NS - I),
             findall(X-Y,
                     ( nth0(S, Values, V),
                       X is Left + S * Step,
                       Y is Bottom - V / YMax * PlotH ),
                     Points),
             (   Of == main
             ->  step_points(Points, Drawn)
             ;   Drawn = Points
             ),
             svg_polyline(Out, Drawn, [stroke=C, 'stroke-width'=Width,
                                       'stroke-linejoin'=round,
                                       'stroke-opacity'=0.9]),
             forall(member(X-Y, Points),
                    format(Out, '<circle cx="~2f" cy="~2f" r="2.6" fill="~w"/>~n',
                           [X, Y, C])),
             LgX is Left + PlotW + 24,
             LgY is PlotTop + 8 + (I - 1) * 20,
             LgX2 is LgX + 20,
             svg_line(Out, LgX, LgY, LgX2, LgY, [stroke=C, 'stroke-width'=3]),
             nth1(I, Result.goal, G),
             quality_label(G, GL),
             (   nth0(GI, Qualities, G)
             ->  quality_colour(GI, GC)
             ;   GC = '#333333'
             ),
             format(atom(Lab), 'column ~w, goal', [I]),
             TX is LgX2 + 6, TY is LgY + 4,
             svg_text(Out, TX, TY, [], Lab),
             atom_length(Lab, LabLen),
             GX is TX + LabLen * 5.6 + 4,
             svg_text(Out, GX, TY, [fill=GC, 'font-weight'=bold], GL) )),
    svg_end(Out).

%   A step plot: the main belief holds its value until the next action
%   changes it, so each point is reached by a horizontal, then a
%   vertical segment (no diagonals that overshoot a quality).
step_points([], []).
step_points([P|Ps], [P|Drawn]) :-
    step_points_(Ps, P, Drawn).

step_points_([], _, []).
step_points_([X-Y|Ps], _-Y0, [X-Y0, X-Y|Drawn]) :-
    step_points_(Ps, X-Y, Drawn).
