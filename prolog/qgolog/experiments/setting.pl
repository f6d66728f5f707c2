:- module(qgolog_experiment_setting,
          [ experiment_setting/2,       % +Options, -Setting
            setting_scale/3,            % +Max, +Width, -Scale
            setting_quality_names/2,    % +Count, -Names
            parse_goals/2,              % +Text, -Goals
            parse_widths/2              % +Text, -Widths
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The setting of an experiment, checked at the door

A setting is a dict

    setting{columns:C, max:Max, width:W, scale:Scale, qualities:Names,
            goals:all|N, seed:S, jobs:J, model:M, planner:P}

Counts per column run over 0..Max.  The scale has a zero quality {0} and
then one quality per Width counts: 1..W, W+1..2W, ..., up to Max, so Width
must divide Max (width 4, max 12 is the paper's scale: zero, small,
medium, large).  With four qualities they get the paper's names; otherwise
`zero, q1, q2, ...`.

Models and planners go together so:

| model                      | planners                            |
|----------------------------|-------------------------------------|
| `paper` (default)          | `optimal` (default), `search`, `brute`, `online` |
| `interval`, `probability`  | `robust` (default), `online`        |

`search` is the paper's own planner: the shortest plan first in lexical
order (qgolog_blocks_lexical, exact); `brute` names the brute-force
oracle qgolog_blocks_brute, which returns the same plans, exponentially
slower.  `online` is the sensing robot of qgolog_blocks_online
(qgolog_experiment_online); with the `interval` or `probability` model it
keeps that belief, with `paper` the default one (probability under
noise, else interval).

    ?- experiment_setting([columns(3), max(6), width(2)], S),
       S.qualities = Qs.
    Qs = [zero, q1, q2, q3].
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(option)).
:- use_module(library(qgolog/qbelief/scale)).

:- multifile prolog:message//1.

%!  experiment_setting(+Options:list, -Setting:dict) is det.
%
%   Check the options `columns(C)`, `max(Max)`, `width(W)`, `goals(G)`
%   (`all` or a positive integer), `seed(S)`, `jobs(J)`, `model(M)`,
%   `planner(P)` and build the setting.  Defaults: 5 columns, max 12,
%   width 4, all goals, seed 1, 2 jobs, the paper model, its default
%   planner.
%
%   @error qgolog(bad_setting(What, Value)) naming the bad value.

experiment_setting(Options, Setting) :-
    must_be(list, Options),
    option(columns(C), Options, 5),
    option(max(Max), Options, 12),
    option(width(W), Options, 4),
    option(goals(Goals0), Options, all),
    option(seed(Seed), Options, 1),
    option(jobs(Jobs), Options, 2),
    option(model(Model), Options, paper),
    check_positive(columns, C),
    check_positive(max, Max),
    check_positive(width, W),
    check_positive(jobs, Jobs),
    (   integer(Seed)
    ->  true
    ;   bad(seed, Seed)
    ),
    (   Max mod W =:= 0
    ->  true
    ;   throw(error(qgolog(bad_setting(width_max(W, Max), W)), _))
    ),
    check_goals(Goals0, Goals),
    check_model(Model),
    default_planner(Model, Planner0),
    option(planner(Planner), Options, Planner0),
    check_planner(Model, Planner),
    setting_scale(Max, W, Scale),
    scale_quality_names(Scale, Names),
    Setting = setting{columns:C, max:Max, width:W, scale:Scale,
                      qualities:Names, goals:Goals, seed:Seed, jobs:Jobs,
                      model:Model, planner:Planner}.

check_positive(What, V) :-
    (   integer(V), V >= 1
    ->  true
    ;   bad(What, V)
    ).

check_goals(all, all) :-
    !.
check_goals(N, N) :-
    integer(N),
    N >= 1,
    !.
check_goals(Text, Goals) :-
    atomic(Text),
    !,
    parse_goals(Text, Goals).
check_goals(V, _) :-
    bad(goals, V).

check_model(Model) :-
    (   model_planners(Model, _)
    ->  true
    ;   bad(model, Model)
    ).

check_planner(Model, Planner) :-
    (   model_planners(_, Ps), memberchk(Planner, Ps)
    ->  (   model_planners(Model, Ok), memberchk(Planner, Ok)
        ->  true
        ;   throw(error(qgolog(bad_setting(model_planner(Model), Planner)), _))
        )
    ;   bad(planner, Planner)
    ).

model_planners(paper,       [optimal, search, brute, online]).
model_planners(interval,    [robust, online]).
model_planners(probability, [robust, online]).

default_planner(Model, Planner) :-
    (   model_planners(Model, [Planner|_])
    ->  true
    ;   bad(model, Model)
    ).

bad(What, Value) :-
    throw(error(qgolog(bad_setting(What, Value)), _)).

%!  parse_goals(+Text, -Goals) is det.
%
%   Goals is `all` or a positive integer.
%
%   @error qgolog(bad_setting(goals, Text)) otherwise.

parse_goals(Text, Goals) :-
    (   Text == all
    ->  Goals = all
    ;   atomic(Text),
        atom_string(Text, S),
        catch(number_string(N, S), _, fail),
        integer(N),
        N >= 1
    ->  Goals = N
    ;   bad(goals, Text)
    ).

%!  parse_widths(+Text, -Widths:list(positive_integer)) is det.
%
%   "2,3,4,6" as a list of positive integers.
%
%   @error qgolog(bad_setting(widths, Text)) otherwise.

parse_widths(Text, Widths) :-
    (   atomic(Text),
        split_string(Text, ",", " ", Parts),
        Parts \== [""],
        maplist(positive_string, Parts, Widths)
    ->  true
    ;   bad(widths, Text)
    ).

positive_string(S, N) :-
    catch(number_string(N, S), _, fail),
    integer(N),
    N >= 1.

%!  setting_scale(+Max:positive_integer, +Width:positive_integer, -Scale) is det.
%
%   The scale with a zero quality and qualities of Width counts up to Max.
%
%   @error qgolog(bad_setting(width_max(Width, Max), Width)) unless Width
%   divides Max.

setting_scale(Max, Width, Scale) :-
    check_positive(max, Max),
    check_positive(width, Width),
    (   Max mod Width =:= 0
    ->  true
    ;   throw(error(qgolog(bad_setting(width_max(Width, Max), Width)), _))
    ),
    K is Max // Width + 1,
    setting_quality_names(K, Names),
    width_scale(Width, Names, Scale).

%!  setting_quality_names(+Count:integer, -Names:list(atom)) is det.
%
%   Names of Count qualities: the paper's four when Count is 4, else
%   `zero, q1, ..., q(Count-1)`.

setting_quality_names(4, [zero, small, medium, large]) :-
    !.
setting_quality_names(K, [zero|Names]) :-
    K1 is K - 1,
    numlist(1, K1, Is),
    maplist([I, N]>>format(atom(N), 'q~w', [I]), Is, Names).

prolog:message(error(qgolog(bad_setting(What, Value)), _)) -->
    setting_message(What, Value).

setting_message(columns, V) -->
    [ 'The number of columns must be a positive integer (got ~q).'-[V] ].
setting_message(max, V) -->
    [ 'The largest count (--max) must be a positive integer (got ~q).'-[V] ].
setting_message(width, V) -->
    [ 'The width of the qualities (--width) must be a positive integer (got ~q).'-[V] ].
setting_message(width_max(W, Max), _) -->
    { findall(D, (between(1, Max, D), Max mod D =:= 0), Ds),
      atomic_list_concat(Ds, ', ', List)
    },
    [ 'Width ~w does not divide the largest count ~w (widths that do: ~w).'-[W, Max, List] ].
setting_message(jobs, V) -->
    [ 'The number of jobs must be a positive integer (got ~q).'-[V] ].
setting_message(seed, V) -->
    [ 'The seed must be an integer (got ~q).'-[V] ].
setting_message(goals, V) -->
    [ 'Goals must be "all" or a positive integer (got ~w).'-[V] ].
setting_message(widths, V) -->
    [ 'Widths must be a comma-separated list of positive integers (got ~q).'-[V] ].
setting_message(model, V) -->
    [ 'Unknown model ~q (known: paper, interval, probability).'-[V] ].
setting_message(planner, V) -->
    [ 'Unknown planner ~q (known: optimal, search, brute, online, robust).'-[V] ].
setting_message(model_planner(Model), P) -->
    { model_planners(Model, Ps),
      atomic_list_concat(Ps, ', ', List)
    },
    [ 'Planner ~w does not go with the ~w model (use: ~w).'-[P, Model, List] ].
setting_message(too_many_plans(N), Limit) -->
    (   { N < 10^15 }
    ->  [ 'The setting needs ~D plans, more than the ~D an experiment enumerates; sample goals with --goals N or use fewer columns.'-[N, Limit] ]
    ;   { F is float(N) },
        [ 'The setting needs ~3e plans, more than the ~D an experiment enumerates; sample goals with --goals N or use fewer columns.'-[F, Limit] ]
    ).
