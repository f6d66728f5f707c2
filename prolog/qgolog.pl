:- module(qgolog,
          [ load_domain/2,              % +File, -Domain
            unload_domain/1,            % +Domain
            run_program/3,              % +Domain, +Program, -Result
            run_program/4,              % +Domain, +Program, +Options, -Result
            scenario_request/2,         % +Scenario, -Request
            solve_scenario/2,           % +Scenario, -Result
            qgolog_version/1            % -Version
          ]).

/** <module> QGolog: the public entry point

    ?- use_module(library(qgolog)).

gives what a user of the pack needs, without knowing the layers under
`prolog/qgolog/`:

  - load a domain file (IndiGolog syntax, see `domains/`) and run a
    program of it offline:

        ?- load_domain('domains/counter.pl', D),
           run_program(D, main, R).
        R = found([add(2), add(3), add(3), switch_on], State,
                  _{depth:4, nodes:11}).

  - solve a moving-blocks scenario (the paper's problem) end to end:
    plan on beliefs, replay the plan through the belief model, run it in
    the simulated world:

        ?- solve_scenario(_{initial:[7,2,0,11,6],
                            goal:[small,small,medium,medium,small]}, R),
           R.final == [4,3,8,8,3].

  - the version of the installed pack, read from its `pack.pl`.

Errors are `error(qgolog(What), _)` terms (or the standard ones of
library(error)) that print_message/2 renders as one sentence.

These predicates are thin wrappers: load_domain/2 is
qgolog_golog_domain:domain_load/2, run_program/4 the engine's offline
search (qgolog_golog_search:search_program/4), scenario_request/2
qgolog_blocks_scenario:scenario_from_file/2 or scenario_from_json/2 and
solve_scenario/2 qgolog_blocks_solve:solve/2.  docs/INTERFACES.md
documents the terms they take and give.
*/

:- use_module(library(error)).
:- use_module(library(qgolog/pack/info)).

%   Before anything else: is this SWI-Prolog recent enough (pack.pl)?
:- prolog_version_check.

:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/qbelief/graded), []).   % graded declarations (hook)
:- use_module(library(qgolog/golog/search)).
:- use_module(library(qgolog/blocks/scenario)).
:- use_module(library(qgolog/blocks/solve)).

%!  load_domain(+File, -Domain:atom) is det.
%
%   Load the domain file File into a fresh module Domain and validate
%   it.  Nothing of the file is called but its declarations.
%
%   @error qgolog(no_domain_file(File)) if File cannot be read;
%   qgolog(at(src(File, Line), What)) for a bad clause.

load_domain(File, Domain) :-
    domain_load(File, Domain).

%!  unload_domain(+Domain:atom) is det.
%
%   Forget a domain loaded by load_domain/2.

unload_domain(Domain) :-
    domain_unload(Domain).

%!  run_program(+Domain, +Program, -Result) is det.
%!  run_program(+Domain, +Program, +Options, -Result) is det.
%
%   Run Program (a Golog program term of Domain, e.g. the name of one of
%   its procedures) offline from the initial situation.  Result is
%   `found(Actions, FinalState, Stats)` for a shortest execution (the
%   first in program order), `no_execution(Stats)` or
%   `bound_reached(Stats)`.  Options: max_depth(N), max_nodes(N),
%   state(S) (start from state S).
%
%   @error the engine's errors for a bad program or domain.

run_program(Domain, Program, Result) :-
    run_program(Domain, Program, [], Result).

run_program(Domain, Program, Options, Result) :-
    search_program(Domain, Program, Options, Result).

%!  scenario_request(+Scenario, -Request:dict) is det.
%
%   Request is the checked request of Scenario: the name of a scenario
%   file (JSON, see `scenarios/`) or a dict with its entries (`initial`,
%   `goal` or `goal_counts`, and optionally `scale`, `planner`, `model`,
%   `trace`, `prior`).
%
%   @error qgolog(bad_scenario(Where, Why)) naming the bad entry;
%   qgolog(bad_file(scenario, File, Why)) for a file that is missing or
%   not JSON.

scenario_request(Scenario, Request) :-
    (   is_dict(Scenario)
    ->  scenario_from_json(Scenario, Request)
    ;   text(Scenario)
    ->  atom_string(File, Scenario),
        scenario_from_file(File, Request)
    ;   must_be(qgolog_scenario, Scenario)
    ).

text(X) :-
    (   atom(X)
    ;   string(X)
    ),
    !.

:- multifile error:has_type/2.
error:has_type(qgolog_scenario, X) :-
    (   is_dict(X)
    ;   text(X)
    ).

%!  solve_scenario(+Scenario, -Result:dict) is det.
%
%   Plan the moving-blocks scenario Scenario (as for scenario_request/2)
%   with its planner and run the plan in the simulated world.  Result
%   has the keys `initial`, `observed`, `goal`, `plan` (`[From, To]`
%   pairs), `moves`, `reached`, `believed`, `final` (the true counts
%   after the plan), `failed`, `achieved` and more (docs/INTERFACES.md).
%
%   @error as for scenario_request/2, and the planners' errors.

solve_scenario(Scenario, Result) :-
    scenario_request(Scenario, Request),
    solve(Request, Result).

%!  qgolog_version(-Version:atom) is det.
%
%   Version is the version of this QGolog, as `version/1` of the
%   pack's `pack.pl` (read as data, never loaded).

qgolog_version(Version) :-
    pack_version(Version).
