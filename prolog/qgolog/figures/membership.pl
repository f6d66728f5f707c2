:- module(qgolog_figures_membership,
          [ write_membership_svg/2,     % +Out, +Scale
            membership_curves/2         % +Scale, -Curves
          ]).

/** <module> The triangular membership functions of a scale (the paper's Fig. 3)

For every quality of the scale, the degree of belief against the number of
blocks in the column, as in the paper's Table 1: the prototype of quality
`k` sits at `G*k` (G the granularity) and the degree falls by 1/G per block
on either side.  Under the axis, the intervals of counts the qualities
name.  A scale that does not fit the paper's model (unequal widths) is drawn
with crisp membership (degree 1 on the quality's interval).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/figures/svg)).

%!  membership_curves(+Scale, -Curves:list) is det.
%
%   Curves is `curve(Quality, Kind, Points)` for every quality of Scale,
%   Points a list of `Count-Degree` (rational degrees) for every count
%   0..Top, Kind `triangular` (paper model) or `crisp`.

membership_curves(Scale, Curves) :-
    scale_top_count(Scale, Top),
    scale_quality_names(Scale, Names),
    (   catch(scale_granularity(Scale, _), error(qgolog(_), _), fail)
    ->  findall(curve(Q, triangular, Points),
                ( member(Q, Names),
                  findall(C-D,
                          ( between(0, Top, C),
                            position_degrees(Scale, C, Pairs),
                            memberchk(Q-D, Pairs) ),
                          Points) ),
                Curves)
    ;   findall(curve(Q, crisp, Points),
                ( member(Q, Names),
                  scale_quality_interval(Scale, Q, L, H),
                  findall(C-D,
                          ( between(0, Top, C),
                            (   C >= L, C =< H
                            ->  D = 1
                            ;   D = 0
                            ) ),
                          Points) ),
                Curves)
    ).

%!  write_membership_svg(+Out, +Scale) is det.
%
%   Write the membership figure of Scale as a standalone SVG document.

write_membership_svg(Out, Scale) :-
    membership_curves(Scale, Curves),
    scale_top_count(Scale, Top),
    Left = 64, Right = 24, PlotTop = 58, PlotH = 220,
    Step is max(18, min(44, 560 / max(1, Top))),
    PlotW is Step * Top,
    W is Left + PlotW + Right + 110,
    H is PlotTop + PlotH + 96,
    Bottom is PlotTop + PlotH,
    format(atom(Title), 'Membership functions of the ~w scale', [Scale.name]),
    svg_begin(Out, W, H, Title),
    TitleX is Left,
    svg_text(Out, TitleX, 26, ['font-size'=15, 'font-weight'=bold], Title),
    % grid and y axis
    forall(member(Y0, [0, 0.25, 0.5, 0.75, 1]),
           ( Y is Bottom - Y0 * PlotH,
             X1 is Left + PlotW,
             (   Y0 =:= 0.5
             ->  Dash = '4 3'
             ;   Dash = none
             ),
             svg_line(Out, Left, Y, X1, Y, [stroke='#dddddd', 'stroke-dasharray'=Dash]),
             LX is Left - 8, LY is Y + 4,
             format(atom(L), '~w', [Y0]),
             svg_text(Out, LX, LY, ['text-anchor'=end, fill='#444444'], L) )),
    svg_line(Out, Left, PlotTop, Left, Bottom, [stroke='#333333']),
    RightX is Left + PlotW,
    svg_line(Out, Left, Bottom, RightX, Bottom, [stroke='#333333']),
    % x ticks
    numlist(0, Top, Ticks),
    svg_x_ticks(Out, Left, Bottom, Step, Ticks),
    XLabelX is Left + PlotW / 2, XLabelY is Bottom + 70,
    svg_text(Out, XLabelX, XLabelY, ['text-anchor'=middle, fill='#333333'],
             'blocks in the column'),
    YLabelY is PlotTop - 14,
    YLabelX is Left - 30,
    svg_text(Out, YLabelX, YLabelY, [fill='#333333'], 'degree of belief'),
    % interval bands
    forall(nth0(I, Scale.qualities, q(Q, Lo, Hi)),
           ( quality_colour(I, Colour),
             BX is Left + (Lo - 0.4) * Step,
             BW is (Hi - Lo + 0.8) * Step,
             BY is Bottom + 26,
             svg_rect(Out, BX, BY, BW, 18, [fill=Colour, 'fill-opacity'=0.18,
                                            stroke=Colour, rx=3]),
             MX is Left + (Lo + Hi) / 2 * Step,
             MY is BY + 13,
             quality_label(Q, QL),
             svg_text(Out, MX, MY, ['text-anchor'=middle, 'font-size'=11], QL) )),
    % curves
    forall(nth0(I, Curves, curve(Q, Kind, Points)),
           ( quality_colour(I, Colour),
             curve_points(Kind, Points, Left, Bottom, Step, PlotH, XY),
             svg_polyline(Out, XY, [stroke=Colour, 'stroke-width'=2.5,
                                    'stroke-linejoin'=round]),
             forall(( member(C-D, Points), D > 0 ),
                    ( CX is Left + C*Step, CY is Bottom - D*PlotH,
                      format(Out, '<circle cx="~w" cy="~w" r="3" fill="~w"/>~n',
                             [CX, CY, Colour]) )),
             LgX is Left + PlotW + 24,
             LgY is PlotTop + 10 + I * 22,
             LgX2 is LgX + 22,
             svg_line(Out, LgX, LgY, LgX2, LgY, [stroke=Colour, 'stroke-width'=3]),
             TX is LgX2 + 6, TY is LgY + 4,
             format(atom(Fl), '~w(n)', [Q]),
             svg_text(Out, TX, TY, [], Fl) )),
    svg_end(Out).

curve_points(triangular, Points, Left, Bottom, Step, PlotH, XY) :-
    maplist(point_xy(Left, Bottom, Step, PlotH), Points, XY).
curve_points(crisp, Points, Left, Bottom, Step, PlotH, XY) :-
    foldl(crisp_xy(Left, Bottom, Step, PlotH), Points, [], XY).

point_xy(Left, Bottom, Step, PlotH, C-D, X-Y) :-
    X is Left + C*Step,
    Y is Bottom - D*PlotH.

crisp_xy(Left, Bottom, Step, PlotH, C-D, XY0, XY) :-
    X0 is Left + (C-0.5)*Step,
    X1 is Left + (C+0.5)*Step,
    Y is Bottom - D*PlotH,
    append(XY0, [X0-Y, X1-Y], XY).
