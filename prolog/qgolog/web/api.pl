:- module(qgolog_web_api,
          [ api_solve/3,                % +Body, +Scales, -Reply
            api_beliefs/3,              % +Count, +Scale, -Reply
            api_scales/2,               % +Dir, -Reply
            known_scales/2,             % +Dir, -Scales
            named_scale/3,              % +Scales, +Name, -Scale
            api_tree/4,                 % +Params, +Scales, -Scale, -Tree
            tree_json/2,                % +Tree, -JSON
            scale_json/2,               % +Scale, -JSON
            error_json/3,               % +Error, -Status, -JSON
            count_parameter/3           % +Key, +Text, -Count
          ]).

/** <module> The web explorer's JSON API, as pure predicates

The HTTP handlers of library(qgolog/web/server) only read the request, call one
of these predicates and reply with the dict it gives.  Nothing here does
I/O on the connection; request data is only ever used as data (checked by
qgolog_blocks_scenario:check_request/2 and must_be/2), never called.

Scales are named: `paper` (built in) and the JSON files in `scales/`, by
their "name" entry.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/scenario)).
:- use_module(library(qgolog/blocks/situation_tree)).
:- use_module(library(qgolog/blocks/world), [observe_counts/3]).
:- autoload(library(qgolog/blocks/solve), [solve/2]).

:- multifile prolog:message//1.

%!  api_solve(+Body:dict, +Scales:list, -Result:dict) is det.
%
%   The reply of `POST /api/solve`: Body is the parsed JSON request
%   (`initial`, `goal` or `goal_counts`, optional `scale` as an object or
%   as the name of a known scale, `planner`, `model`, `trace`).  Result is
%   the solve result of qgolog_blocks_solve:solve/2, plus `qualities` (the
%   scale's quality names in order).
%
%   @error qgolog(bad_scenario(request, Why)) and others for bad input.

api_solve(Body, Scales, Result) :-
    (   is_dict(Body)
    ->  true
    ;   throw(error(qgolog(bad_scenario(request, not_object)), _))
    ),
    (   get_dict(scale, Body, Name), atom(Name)
    ->  named_scale(Scales, Name, Scale),
        Body1 = Body.put(scale, Scale)
    ;   get_dict(scale, Body, Object), is_dict(Object)
    ->  scale_from_json(Object, Scale),
        Body1 = Body.put(scale, Scale)
    ;   Body1 = Body
    ),
    scenario_from_json(Body1, Request),
    solve(Request, Result0),
    scale_quality_names(Request.scale, Names),
    Result = Result0.put(qualities, Names).

%!  api_beliefs(+Count:nonneg, +Scale, -Reply:dict) is det.
%
%   The paper's Table 1 for a column first seen with Count blocks:
%   `rows` has one entry for every count from the top of the scale down
%   to 0, `{"count":C, "quality":Q, "degrees":{Quality:Degree,...}}`,
%   the degrees after Count-C blocks were taken; `degrees` is null above
%   Count.
%
%   @error qgolog(count_out_of_scale(Count, Max)) above the top.

api_beliefs(Count, Scale, Reply) :-
    must_be(nonneg, Count),
    count_quality(Scale, Count, Seen),
    observed_belief(Scale, Seen, pb(P0, _)),
    scale_top_count(Scale, Max),
    numlist(0, Max, Up),
    reverse(Up, Counts),
    maplist(belief_row(Scale, Count, P0), Counts, Rows),
    scale_quality_names(Scale, Names),
    Reply = _{count:Count, observed:Seen, scale:Scale.name,
              qualities:Names, rows:Rows}.

belief_row(Scale, Count, P0, C, Row) :-
    count_quality(Scale, C, Q),
    (   C > Count
    ->  Degrees = null
    ;   P is P0 - (Count - C),
        position_degrees(Scale, P, Pairs),
        float_pairs(Pairs, FPairs),
        dict_pairs(Degrees, _, FPairs)
    ),
    Row = _{count:C, quality:Q, degrees:Degrees}.

float_pairs(Pairs, FPairs) :-
    maplist([K-V, K-F]>>(F is float(V)), Pairs, FPairs).

%!  known_scales(+Dir, -Scales:list) is det.
%
%   Scales is `Source-Scale` for the paper's scale (Source `builtin`) and
%   every valid `*.json` scale file in Dir (Source the file's base name),
%   by name; a file whose name repeats an earlier one is left out.

known_scales(Dir, Scales) :-
    paper_scale(Paper),
    (   exists_directory(Dir)
    ->  directory_files(Dir, Entries0),
        msort(Entries0, Entries),
        findall(Base-S,
                ( member(Base, Entries),
                  file_name_extension(_, json, Base),
                  directory_file_path(Dir, Base, File),
                  catch(scale_from_file(File, S), _, fail) ),
                Files)
    ;   Files = []
    ),
    foldl(add_scale, Files, [builtin-Paper], Scales0),
    reverse(Scales0, Scales).

add_scale(Source-S, Scales0, Scales) :-
    (   member(_-S0, Scales0), S0.name == S.name
    ->  Scales = Scales0
    ;   Scales = [Source-S|Scales0]
    ).

%!  named_scale(+Scales:list, +Name, -Scale) is det.
%
%   @error qgolog(unknown_scale(Name, Names)) when no scale has Name.

named_scale(Scales, Name, Scale) :-
    (   member(_-S, Scales), S.name == Name
    ->  Scale = S
    ;   findall(N, (member(_-S1, Scales), get_dict(name, S1, N)), Names),
        throw(error(qgolog(unknown_scale(Name, Names)), _))
    ).

%!  api_scales(+Dir, -Reply:dict) is det.
%
%   The reply of `GET /api/scales`.

api_scales(Dir, _{scales:JSON}) :-
    known_scales(Dir, Scales),
    maplist(source_scale_json, Scales, JSON).

source_scale_json(Source-S, J) :-
    scale_json(S, J0),
    put_dict(source, J0, Source, J).

%!  scale_json(+Scale, -JSON:dict) is det.
%
%   Scale as in scale files, plus `granularity` (null when the scale does
%   not fit the paper's model).

scale_json(Scale, _{name:Scale.name, qualities:Qs, granularity:G}) :-
    maplist([q(N, L, H), _{name:N, min:L, max:H}]>>true, Scale.qualities, Qs),
    (   catch(scale_granularity(Scale, G0), error(qgolog(_), _), fail)
    ->  G = G0
    ;   G = null
    ).

%!  api_tree(+Params:dict, +Scales:list, -Scale, -Tree:dict) is det.
%
%   The situation tree for the parameters of `GET /api/tree`: Params has
%   `initial` and `goal` (comma-separated texts), optional `scale` (a
%   name), `planner`, `depth` (1..3), `focus` (a path `1-3,1-3`) and
%   `plan` (a path; then nothing is solved).
%
%   @error qgolog(bad_parameter(Name, Value)) for a malformed parameter.

api_tree(Params, Scales, Scale, Tree) :-
    (   get_dict(scale, Params, Name)
    ->  named_scale(Scales, Name, Scale)
    ;   paper_scale(Scale)
    ),
    required(Params, initial, InitialText),
    required(Params, goal, GoalText),
    split_list(initial, InitialText, Parts),
    maplist(count_part(initial), Parts, Initial),
    split_list(goal, GoalText, Goal),
    R0 = _{initial:Initial, goal:Goal, scale:Scale},
    (   get_dict(planner, Params, Planner)
    ->  R = R0.put(planner, Planner)
    ;   R = R0
    ),
    (   get_dict(depth, Params, D0)
    ->  (   atom_number(D0, D), integer(D), between(1, 3, D)
        ->  true
        ;   throw(error(qgolog(bad_parameter(depth, D0)), _))
        )
    ;   D = 2
    ),
    path_option(Params, focus, focus, O1),
    path_option(Params, plan, plan, O2),
    check_request(R, Checked),
    observe_counts(Scale, Checked.initial, Observed),
    maplist(check_path_option(Scale, Observed), O1),
    maplist(check_path_option(Scale, Observed), O2),
    append([[depth(D)], O1, O2], Options),
    scenario_situation_tree(R, Options, Scale, Tree).

%   A plan or focus path must be a sequence of moves the robot can make:
%   columns that exist, From \== To, and a From it does not believe
%   empty (the paper model's precondition), in order from the observed
%   beliefs.
check_path_option(Scale, Observed, Option) :-
    Option =.. [Key, Path],
    length(Observed, N),
    maplist(observed_belief(Scale), Observed, B0),
    foldl(path_move(Scale, Key, N), Path, 1-B0, _).

path_move(Scale, Key, N, [F, T], I-B0, I1-B) :-
    (   between(1, N, F), between(1, N, T)
    ->  true
    ;   throw(error(qgolog(bad_path(Key, I, [F, T], no_column(N))), _))
    ),
    (   F =\= T
    ->  true
    ;   throw(error(qgolog(bad_path(Key, I, [F, T], same_column)), _))
    ),
    nth1(F, B0, BF0),
    (   take_possible(Scale, BF0)
    ->  true
    ;   throw(error(qgolog(bad_path(Key, I, [F, T], believed_empty)), _))
    ),
    belief_after_take(Scale, BF0, BF),
    replace_nth1(F, B0, BF, B1),
    nth1(T, B1, BT0),
    belief_after_put(Scale, BT0, BT),
    replace_nth1(T, B1, BT, B),
    I1 is I + 1.

replace_nth1(I, List0, X, List) :-
    nth1(I, List0, _, Rest),
    nth1(I, List, X, Rest).

required(Params, Key, Value) :-
    (   get_dict(Key, Params, Value)
    ->  true
    ;   throw(error(qgolog(bad_parameter(Key, missing)), _))
    ).

split_list(Key, Text, Parts) :-
    (   atomic(Text)
    ->  split_string(Text, ",", " ", Parts0),
        exclude(==(""), Parts0, Parts1),
        maplist([S, A]>>atom_string(A, S), Parts1, Parts)
    ;   throw(error(qgolog(bad_parameter(Key, Text)), _))
    ),
    (   Parts == []
    ->  throw(error(qgolog(bad_parameter(Key, Text)), _))
    ;   true
    ).

count_part(Key, A, N) :-
    count_parameter(Key, A, N).

%!  count_parameter(+Key, +Text, -Count:nonneg) is det.
%
%   Count written in Text with decimal digits only (no 0x5, 5_000 or
%   1.0e3, which Prolog's number syntax would accept).
%
%   @error qgolog(bad_parameter(Key, Text)) otherwise.

count_parameter(Key, Text, N) :-
    (   atomic(Text),
        atom_codes(Text, Codes),
        Codes = [_|_],
        forall(member(C, Codes), between(0'0, 0'9, C))
    ->  number_codes(N, Codes)
    ;   throw(error(qgolog(bad_parameter(Key, Text)), _))
    ).

path_option(Params, Key, Name, Options) :-
    (   get_dict(Key, Params, Text)
    ->  (   catch(path_moves(Text, Path), _, fail)
        ->  Opt =.. [Name, Path],
            Options = [Opt]
        ;   throw(error(qgolog(bad_parameter(Key, Text)), _))
        )
    ;   Options = []
    ).

path_moves(Text, Path) :-
    atom_string(Text, S),
    (   S == ""
    ->  Path = []
    ;   split_string(S, ",", " ", Parts),
        maplist([P, [F,T]]>>( split_string(P, "-", " ", [FS, TS]),
                              number_string(F, FS), number_string(T, TS),
                              integer(F), integer(T) ),
                Parts, Path)
    ).

%!  tree_json(+Tree:dict, -JSON:dict) is det.
%
%   The situation tree with its beliefs as `{"position":P, "main":Q}` and
%   degrees as objects with float values.

tree_json(Tree, JSON) :-
    maplist([pb(P, M), _{position:P, main:M}]>>true, Tree.beliefs, Beliefs),
    maplist([Pairs, D]>>( float_pairs(Pairs, F), dict_pairs(D, _, F) ),
            Tree.degrees, Degrees),
    maplist(tree_json, Tree.children, Children),
    JSON0 = _{path:Tree.path, action:Tree.action, beliefs:Beliefs,
              believed:Tree.believed, degrees:Degrees,
              goal_met:Tree.goal_met, on_plan:Tree.on_plan,
              children:Children, elided:Tree.elided},
    (   get_dict(goal, Tree, Goal)
    ->  JSON = JSON0.put(_{goal:Goal, plan:Tree.plan})
    ;   JSON = JSON0
    ).

%!  error_json(+Error, -Status:integer, -JSON:dict) is det.
%
%   The HTTP status and the JSON body `{"error": Message}` for an
%   exception raised while answering a request: 400 for bad input, 503
%   when the time limit was exceeded, 500 otherwise.

error_json(time_limit_exceeded(Limit), 503, _{error:Msg}) :-
    !,
    format(string(Msg), 'The request took longer than the time limit of ~w s; try a smaller problem or another planner.', [Limit]).
error_json(E, Status, _{error:Msg}) :-
    message_text(E, Msg),
    (   E \= error(existence_error(procedure, _), _),
        bad_input(E)
    ->  Status = 400
    ;   Status = 500
    ).

bad_input(error(qgolog(_), _)).
bad_input(error(type_error(_, _), _)).
bad_input(error(domain_error(_, _), _)).
bad_input(error(existence_error(_, _), _)).
bad_input(error(syntax_error(_), _)).
bad_input(error(instantiation_error, _)).

message_text(E, Msg) :-
    (   catch(phrase(prolog:message(E), Lines), _, fail)
    ->  true
    ;   catch(phrase('$messages':translate_message(E), Lines), _, fail)
    ->  true
    ;   Lines = ['~q'-[E]]
    ),
    with_output_to(string(S0), print_message_lines(current_output, '', Lines)),
    split_string(S0, "\n", " \t", Parts0),
    exclude(==(""), Parts0, Parts),
    atomic_list_concat(Parts, ' ', A),
    atom_string(A, Msg).

prolog:message(error(qgolog(unknown_scale(Name, Names)), _)) -->
    { atomic_list_concat(Names, ', ', List) },
    [ 'Unknown scale "~w" (known: ~w).'-[Name, List] ].
prolog:message(error(qgolog(bad_path(Key, I, [F, T], Why)), _)) -->
    [ 'Bad value for the parameter "~w": move ~w, ~w-~w, '-[Key, I, F, T] ],
    path_why(Why, F).
prolog:message(error(qgolog(bad_parameter(Key, missing)), _)) -->
    !,
    [ 'The parameter "~w" is missing.'-[Key] ].
prolog:message(error(qgolog(bad_parameter(Key, Value)), _)) -->
    [ 'Bad value for the parameter "~w": ~q.'-[Key, Value] ].

path_why(no_column(N), _) -->
    [ 'names a column that does not exist (there are ~w).'-[N] ].
path_why(same_column, _) -->
    [ 'moves a block from a column to itself.' ].
path_why(believed_empty, F) -->
    [ 'is impossible: the robot believes column ~w is empty then.'-[F] ].
