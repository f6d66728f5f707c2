:- module(qgolog_figures_scenario,
          [ write_scenario_svg/4        % +Out, +Scale, +Counts, +Options
          ]).

/** <module> The basic scenario setup (the paper's Fig. 1)

Columns of cubic blocks on a table, the robot with its arm in front of
them.  Under each column: its number, its true count and the quality the
robot sees (through the scale); a goal, when given, is written below.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/figures/svg)).

%!  write_scenario_svg(+Out, +Scale, +Counts:list(nonneg), +Options) is det.
%
%   Write the scenario figure for columns with these true counts.
%   Options: goal(+Qualities) adds a row with the goal qualities;
%   title(+Text) replaces the default title.
%
%   @error qgolog(count_out_of_scale(C, Max)) for a count above the scale.

write_scenario_svg(Out, Scale, Counts, Options) :-
    must_be(list(nonneg), Counts),
    maplist(count_quality(Scale), Counts, Observed),
    option(goal(Goal), Options, []),
    option(title(Title), Options, 'The basic scenario setup'),
    length(Counts, N),
    max_list([1|Counts], MaxC),
    Block = 20, Gap = 30,
    ColW is Block + Gap,
    RobotW = 120,
    Left is RobotW + 40,
    TableY is 60 + MaxC * Block + 10,
    W is Left + N * ColW + 30,
    (   Goal == []
    ->  H is TableY + 84
    ;   H is TableY + 104
    ),
    svg_begin(Out, W, H, Title),
    svg_text(Out, 20, 26, ['font-size'=15, 'font-weight'=bold], Title),
    % table
    TX0 is Left - 20, TX1 is W - 10,
    svg_rect(Out, TX0, TableY, TX1 - TX0, 8, [fill='#8d6e63', rx=2]),
    robot(Out, TableY, Left),
    forall(nth1(I, Counts, C),
           column(Out, Scale, Left, ColW, Block, TableY, I, C, Observed, Goal)),
    LabelX is Left - 28,
    Y1 is TableY + 26, Y2 is TableY + 44, Y3 is TableY + 62, Y4 is TableY + 80,
    svg_text(Out, LabelX, Y1, ['text-anchor'=end, fill='#555555'], column),
    svg_text(Out, LabelX, Y2, ['text-anchor'=end, fill='#555555'], blocks),
    svg_text(Out, LabelX, Y3, ['text-anchor'=end, fill='#555555'], seen),
    (   Goal == []
    ->  true
    ;   svg_text(Out, LabelX, Y4, ['text-anchor'=end, fill='#555555'], goal)
    ),
    svg_end(Out).

column(Out, Scale, Left, ColW, Block, TableY, I, C, Observed, Goal) :-
    X is Left + (I-1) * ColW,
    nth1(I, Observed, Q),
    scale_quality_index(Scale, Q, QI),
    quality_colour(QI, Colour),
    forall(between(1, C, K),
           ( Y is TableY - K * Block,
             svg_rect(Out, X, Y, Block, Block,
                      [fill=Colour, 'fill-opacity'=0.85, stroke='#333333',
                       'stroke-width'=1, rx=2]) )),
    MX is X + Block / 2,
    Y1 is TableY + 26, Y2 is TableY + 44, Y3 is TableY + 62, Y4 is TableY + 80,
    svg_text(Out, MX, Y1, ['text-anchor'=middle, 'font-weight'=bold], I),
    svg_text(Out, MX, Y2, ['text-anchor'=middle], C),
    quality_label(Q, QL),
    svg_text(Out, MX, Y3, ['text-anchor'=middle, fill=Colour, 'font-weight'=bold], QL),
    (   nth1(I, Goal, G)
    ->  quality_label(G, GL),
        svg_text(Out, MX, Y4, ['text-anchor'=middle, fill='#333333'], GL)
    ;   true
    ).

%   A simple robot: body, head with an eye looking at the columns, and an
%   arm reaching towards them.
robot(Out, TableY, Left) :-
    BodyY is TableY - 70,
    svg_rect(Out, 30, BodyY, 50, 70, [fill='#cfd8dc', stroke='#37474f', 'stroke-width'=2, rx=6]),
    HeadY is BodyY - 34,
    svg_rect(Out, 36, HeadY, 38, 30, [fill='#eceff1', stroke='#37474f', 'stroke-width'=2, rx=5]),
    EyeY is HeadY + 14,
    format(Out, '<circle cx="64" cy="~w" r="5" fill="#37474f"/>~n', [EyeY]),
    AntY is HeadY - 10,
    svg_line(Out, 55, HeadY, 55, AntY, [stroke='#37474f', 'stroke-width'=2]),
    format(Out, '<circle cx="55" cy="~w" r="3" fill="#e53935"/>~n', [AntY]),
    ArmY is BodyY + 20,
    ElbowX = 110, ElbowY is ArmY - 30,
    HandX is Left - 16, HandY is ElbowY - 10,
    svg_polyline(Out, [80-ArmY, ElbowX-ElbowY, HandX-HandY],
                 [stroke='#37474f', 'stroke-width'=5, 'stroke-linecap'=round,
                  'stroke-linejoin'=round]),
    G1 is HandY - 6, G2 is HandY + 6, GX is HandX + 8,
    svg_line(Out, HandX, G1, GX, G1, [stroke='#37474f', 'stroke-width'=3]),
    svg_line(Out, HandX, G2, GX, G2, [stroke='#37474f', 'stroke-width'=3]),
    WheelY is TableY - 2,
    format(Out, '<circle cx="42" cy="~w" r="7" fill="#37474f"/>~n', [WheelY]),
    format(Out, '<circle cx="68" cy="~w" r="7" fill="#37474f"/>~n', [WheelY]),
    svg_text(Out, 55, TableY + 26, ['text-anchor'=middle, fill='#555555'], robot).
