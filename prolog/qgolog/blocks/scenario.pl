:- module(qgolog_blocks_scenario,
          [ scenario_from_file/2,       % +File, -Request
            scenario_from_json/2,       % +Dict, -Request
            scenario_file_dict/2,       % +File, -Dict
            check_request/2,            % +Request0, -Request
            json_file_dict/3            % +File, +Kind, -Dict
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Moving-blocks scenarios: reading and checking them

A scenario file is JSON:

    {"initial": [7, 2, 0, 11, 6],
     "goal": ["small", "small", "medium", "medium", "small"]}

or, instead of "goal", "goal_counts": [4, 3, 8, 8, 3] (a goal configuration
that the robot observes, as in the paper's setup), with optional "scale"
(a scale object as in scale files, or the path of a scale file relative to
the scenario file), "planner", "model" and "prior" entries.

A request is a dict with the keys `initial`, `goal` (quality atoms),
`scale` (a scale dict), `planner`, `model`, `trace` and optionally
`prior`.  check_request/2 validates everything a user can get wrong and
fills in defaults, so the planners can trust what they get.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/json_text)).

:- multifile prolog:message//1.

%!  json_file_dict(+File, +Kind, -Dict) is det.
%
%   Read File as JSON (strings as atoms).  Kind names what the file is
%   for in error messages.
%
%   @error qgolog(bad_file(Kind, File, Why)) if it is missing or malformed.

json_file_dict(File, Kind, Dict) :-
    must_be(atomic, File),
    (   data_file_problem(File, Problem)
    ->  throw(error(qgolog(bad_file(Kind, File, Problem)), _))
    ;   true
    ),
    (   utf8_file_text(File, Text)
    ->  true
    ;   throw(error(qgolog(bad_file(Kind, File, not_utf8)), _))
    ),
    json_text_dict(Text, Dict, Why),
    (   Why == ok
    ->  true
    ;   throw(error(qgolog(bad_file(Kind, File, Why)), _))
    ).

%!  scenario_from_file(+File, -Request) is det.
%
%   Read and check a scenario file.

scenario_from_file(File, Request) :-
    scenario_file_dict(File, Dict1),
    catch(scenario_from_json(Dict1, Request),
          error(qgolog(bad_scenario(_, Why)), _),
          throw(error(qgolog(bad_scenario(File, Why)), _))).

%!  scenario_file_dict(+File, -Dict) is det.
%
%   The JSON object of a scenario file, unchecked, with a "scale" given
%   as a file path (relative to the scenario file) read into a scale.

scenario_file_dict(File, Dict1) :-
    json_file_dict(File, scenario, Dict),
    (   is_dict(Dict)
    ->  true
    ;   throw(error(qgolog(bad_scenario(File, not_object)), _))
    ),
    file_directory_name(File, Dir),
    (   get_dict(scale, Dict, Path), atom(Path)
    ->  (   is_absolute_file_name(Path)
        ->  ScaleFile = Path
        ;   directory_file_path(Dir, Path, ScaleFile)
        ),
        scale_from_file(ScaleFile, Scale),
        put_dict(scale, Dict, Scale, Dict1)
    ;   Dict1 = Dict
    ).

%!  scenario_from_json(+Dict, -Request) is det.
%
%   Turn a JSON object (a scenario file, an HTTP request body) into a
%   checked request.

scenario_from_json(Dict, Request) :-
    (   is_dict(Dict)
    ->  true
    ;   bad(not_object)
    ),
    dict_pairs(Dict, _, Pairs),
    forall(member(Key-_, Pairs),
           (   scenario_key(Key)
           ->  true
           ;   bad(unknown_key(Key))
           )),
    (   get_dict(scale, Dict, S0)
    ->  (   checked_scale(S0)
        ->  Scale = S0
        ;   is_dict(S0), get_dict(qualities, S0, _)
        ->  scale_from_json(S0, Scale)
        ;   bad(bad_scale_entry)
        )
    ;   paper_scale(Scale)
    ),
    R0 = _{scale:Scale},
    copy_keys([initial, goal, goal_counts, planner, model, trace, prior,
               noise, seed, max_nodes, closest_nodes], Dict, R0, R1),
    check_request(R1, Request).

%   A scale dict made by qgolog_qbelief_scale (tagged `scale`); JSON objects
%   have an unbound tag.
checked_scale(S) :-
    is_dict(S, Tag),
    Tag == scale.

scenario_key(initial).
scenario_key(goal).
scenario_key(goal_counts).
scenario_key(scale).
scenario_key(planner).
scenario_key(model).
scenario_key(trace).
scenario_key(prior).
scenario_key(noise).
scenario_key(seed).
scenario_key(max_nodes).
scenario_key(closest_nodes).
scenario_key(name).
scenario_key(description).

copy_keys([], _, R, R).
copy_keys([K|Ks], D, R0, R) :-
    (   get_dict(K, D, V)
    ->  put_dict(K, R0, V, R1)
    ;   R1 = R0
    ),
    copy_keys(Ks, D, R1, R).

%!  check_request(+Request0:dict, -Request:dict) is det.
%
%   Validate a request and fill in defaults (paper scale, planner
%   `search`, model `paper` — `probability` for the robust planner —,
%   no trace).  A goal given as counts is
%   observed through the scale.
%
%   @error qgolog(bad_scenario(request, Why)) naming the bad value.

check_request(R0, R) :-
    (   get_dict(scale, R0, Scale)
    ->  true
    ;   paper_scale(Scale)
    ),
    (   get_dict(initial, R0, Initial)
    ->  check_counts(Scale, initial, Initial)
    ;   bad(missing(initial))
    ),
    length(Initial, N),
    (   N > 0
    ->  true
    ;   bad(no_columns)
    ),
    request_goal(R0, Scale, N, Goal),
    option_value(R0, planner, search, [search, engine, optimal, robust], Planner),
    (   Planner == robust
    ->  DefaultModel = probability
    ;   DefaultModel = paper
    ),
    option_value(R0, model, DefaultModel, [paper, interval, probability], Model),
    (   get_dict(trace, R0, Trace)
    ->  (   memberchk(Trace, [true, false])
        ->  true
        ;   bad(not_boolean(trace, Trace))
        )
    ;   Trace = false
    ),
    R1a = R0.put(_{scale:Scale, initial:Initial, goal:Goal,
                   planner:Planner, model:Model, trace:Trace}),
    forall(( member(Key, [max_nodes, closest_nodes]),
             get_dict(Key, R0, V) ),
           (   integer(V), V > 0
           ->  true
           ;   bad(not_positive(Key, V))
           )),
    (   get_dict(prior, R0, Prior0)
    ->  request_prior(Prior0, N, Prior),
        R1 = R1a.put(prior, Prior)
    ;   R1 = R1a
    ),
    (   del_dict(goal_counts, R1, _, R)
    ->  true
    ;   R = R1
    ).

request_goal(R0, Scale, N, Goal) :-
    (   get_dict(goal, R0, Goal0)
    ->  (   get_dict(goal_counts, R0, _)
        ->  bad(both_goals)
        ;   true
        ),
        (   is_list(Goal0)
        ->  true
        ;   bad(not_list(goal, Goal0))
        ),
        maplist(goal_quality(Scale), Goal0, Goal)
    ;   get_dict(goal_counts, R0, Counts)
    ->  check_counts(Scale, goal_counts, Counts),
        maplist(count_quality(Scale), Counts, Goal)
    ;   bad(missing(goal))
    ),
    length(Goal, GN),
    (   GN =:= N
    ->  true
    ;   bad(goal_length(GN, N))
    ).

goal_quality(Scale, Text, Quality) :-
    (   atomic(Text), \+ number(Text)
    ->  parse_quality(Scale, Text, Quality)
    ;   bad(bad_quality(Text))
    ).

check_counts(Scale, Key, Counts) :-
    (   is_list(Counts)
    ->  true
    ;   bad(not_list(Key, Counts))
    ),
    scale_top_count(Scale, Max),
    forall(member(C, Counts), check_count(Key, Max, C)).

check_count(Key, Max, C) :-
    (   integer(C)
    ->  true
    ;   bad(not_count(Key, C))
    ),
    (   C >= 0
    ->  true
    ;   bad(negative(Key, C))
    ),
    (   C =< Max
    ->  true
    ;   bad(above_top(Key, C, Max))
    ).

%   "prior": one entry per column, "uniform" or an object mapping counts
%   to weights ({"5": 0.5, "6": 0.5}); weights become exact rationals.
%   Whether they sum to 1 and lie in the observed interval is checked by
%   the belief model.
request_prior(Prior0, N, Prior) :-
    (   is_list(Prior0), length(Prior0, N)
    ->  maplist(column_prior, Prior0, Prior)
    ;   bad(bad_prior(Prior0, N))
    ).

column_prior(uniform, uniform) :-
    !.
column_prior(Entry, uniform) :-
    Entry == "uniform",
    !.
column_prior(Pairs, Pairs) :-
    is_list(Pairs),
    !.
column_prior(Dict, Pairs) :-
    is_dict(Dict),
    !,
    dict_pairs(Dict, _, Pairs0),
    maplist(prior_pair, Pairs0, Pairs1),
    keysort(Pairs1, Pairs).
column_prior(Entry, _) :-
    bad(bad_prior_entry(Entry)).

prior_pair(Key-W0, Count-W) :-
    (   atom_number(Key, Count), integer(Count)
    ->  true
    ;   bad(bad_prior_entry(Key))
    ),
    (   number(W0)
    ->  W is rationalize(W0)
    ;   bad(bad_prior_entry(W0))
    ).

option_value(R0, Key, Default, Allowed, Value) :-
    (   get_dict(Key, R0, V0)
    ->  (   atomic(V0), atom_string(V, V0), memberchk(V, Allowed)
        ->  Value = V
        ;   bad(unknown_value(Key, V0, Allowed))
        )
    ;   Value = Default
    ).

bad(Why) :-
    throw(error(qgolog(bad_scenario(request, Why)), _)).

prolog:message(error(qgolog(bad_file(Kind, File, Why)), _)) -->
    [ 'Cannot read ~w file ~w: '-[Kind, File] ],
    file_why(Why).
prolog:message(error(qgolog(bad_scenario(Where, Why0)), _)) -->
    { dicts_as_json(Why0, Why) },
    (   { Where == request }
    ->  []
    ;   [ 'Scenario ~w: '-[Where] ]
    ),
    scenario_why(Why).

file_why(no_file) --> [ 'no such file.' ].
file_why(directory) --> [ 'it is a directory, not a file.' ].
file_why(not_regular) --> [ 'it is not a regular file.' ].
file_why(no_permission) --> [ 'permission denied.' ].
file_why(duplicate_key(K)) --> [ 'malformed JSON (the key "~w" appears twice in one object).'-[K] ].
file_why(json(What)) --> [ 'malformed JSON (~w).'-[What] ].
file_why(not_utf8) --> [ 'it is not valid UTF-8 text.' ].

scenario_why(not_object) -->
    [ 'expected a JSON object with "initial" and "goal" (or "goal_counts").' ].
scenario_why(unknown_key(K)) --> [ 'unknown key "~w".'-[K] ].
scenario_why(bad_scale_entry) -->
    [ '"scale" must be a scale object or the path of a scale file.' ].
scenario_why(missing(K)) --> [ 'the ~w is missing.'-[K] ].
scenario_why(no_columns) --> [ 'there must be at least one column.' ].
scenario_why(both_goals) --> [ 'give either a goal or goal counts, not both.' ].
scenario_why(not_list(K, V)) --> [ 'the ~w must be a list (got ~q).'-[K, V] ].
scenario_why(bad_quality(V)) --> [ 'a goal quality must be a name (got ~q).'-[V] ].
scenario_why(not_count(K, V)) --> [ '~w: ~q is not a count (a non-negative integer).'-[K, V] ].
scenario_why(negative(K, V)) --> [ '~w: count ~w is negative.'-[K, V] ].
scenario_why(above_top(K, V, Max)) -->
    [ '~w: count ~w is above the top of the scale (~w).'-[K, V, Max] ].
scenario_why(goal_length(G, N)) -->
    [ 'the goal has ~w columns but the initial configuration has ~w.'-[G, N] ].
scenario_why(unknown_value(K, V, Allowed)) -->
    { atomic_list_concat(Allowed, ', ', A) },
    [ 'unknown ~w "~w" (one of: ~w).'-[K, V, A] ].
scenario_why(bad_prior(P, N)) -->
    [ '"prior" must be a list of ~w entries, one per column (got ~q).'-[N, P] ].
scenario_why(bad_prior_entry(E)) -->
    [ 'a prior entry must be "uniform" or an object {"count": weight, ...} (got ~q).'-[E] ].
scenario_why(not_positive(K, V)) -->
    [ '~w must be a positive integer (got ~q).'-[K, V] ].
scenario_why(not_boolean(K, V)) --> [ '~w must be true or false (got ~q).'-[K, V] ].
