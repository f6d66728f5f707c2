:- module(qgolog_experiment_granularity,
          [ granularity_experiment/4    % +Options, +Widths, +RunOptions, -Results
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Success rates against the width of the qualities

The same figures as qgolog_experiment_success:success_experiment/3, once per
width of the qualities, the largest count fixed (12 by default): width 4
is the paper's scale (4 qualities), width 2 has 7 qualities, width 6 has
3, width 12 has 2 (zero and "some").  Every width must divide the
largest count.

With all goals the number of plans grows as K^(2C) (K qualities, C
columns), so the command's default is 3 columns; 5 columns with width 2
(7^10 plans) need sampled goals (`goals(N)`).

    ?- granularity_experiment([columns(2), max(4)], [1, 2, 4], [], Rs),
       maplist([R, W-F]>>(W = R.setting.width, F = R.all), Rs, Pairs).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(option)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/success)).

%!  granularity_experiment(+Options:list, +Widths:list(positive_integer),
%!                         +RunOptions:list, -Results:list(dict)) is det.
%
%   Options are those of experiment_setting/2 without `width`; one
%   result per width, in the order of Widths.  RunOptions are passed to
%   success_experiment/3.
%
%   @error qgolog(bad_setting(What, Value)) as experiment_setting/2, for
%   the first bad width.

granularity_experiment(Options, Widths, RunOptions, Results) :-
    must_be(list(positive_integer), Widths),
    (   Widths == []
    ->  throw(error(qgolog(bad_setting(widths, Widths)), _))
    ;   true
    ),
    maplist({Options}/[W, S]>>experiment_setting([width(W)|Options], S),
            Widths, Settings),
    maplist({RunOptions}/[S, R]>>success_experiment(S, RunOptions, R),
            Settings, Results).
