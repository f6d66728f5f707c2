:- module(test_api, []).

/*  The public entry point, used as a user of the installed pack would:
    of QGolog only library(qgolog) is loaded here.
*/

:- use_module(library(plunit)).
:- use_module(library(qgolog)).
:- use_module(library(lists), [append/3, last/2]).

top_file(Rel, File) :-
    module_property(test_api, file(This)),
    file_directory_name(This, TestDir),
    file_directory_name(TestDir, Top),
    directory_file_path(Top, Rel, File).

:- begin_tests(api).

test(exports_the_documented_api) :-
    module_property(qgolog, exports(Exports)),
    msort(Exports, Sorted),
    assertion(Sorted == [ load_domain/2, qgolog_version/1, run_program/3,
                          run_program/4, scenario_request/2,
                          solve_scenario/2, unload_domain/1 ]).

test(run_a_procedure_of_a_domain_file) :-
    top_file('domains/counter.pl', File),
    load_domain(File, D),
    run_program(D, main, R),
    assertion(R = found([add(2), add(3), add(3), switch_on], _, _)),
    R = found(_, _, Stats),
    assertion(Stats.depth == 4),
    unload_domain(D).

test(run_with_options_is_bounded) :-
    top_file('domains/counter.pl', File),
    load_domain(File, D),
    run_program(D, main, [max_depth(3)], R1),
    assertion(R1 = bound_reached(_{bound:max_depth(3), nodes:_, depth:3})),
    run_program(D, main, [max_nodes(2)], R2),
    assertion(R2 = bound_reached(_{bound:max_nodes(2), nodes:_, depth:_})),
    unload_domain(D).

test(no_such_domain_file, [error(qgolog(no_domain_file('no/such/domain.pl')))]) :-
    load_domain('no/such/domain.pl', _).

test(solve_the_papers_table3_from_a_dict) :-
    solve_scenario(_{initial:[7,2,0,11,6],
                     goal:[small,small,medium,medium,small]}, R),
    assertion(R.final == [4,3,8,8,3]),
    assertion(R.moves == 9),
    assertion(R.achieved == [true,true,true,true,true]),
    assertion(R.reached == true).

test(solve_the_papers_table5_from_a_file) :-
    top_file('scenarios/table5.json', File),
    solve_scenario(File, R),
    assertion(R.final == [8,0,3,4,10]),
    assertion(R.achieved == [false,true,true,true,true]),
    assertion(R.reached == true).       % believed reached; the world differs

test(scenario_request_fills_in_defaults) :-
    scenario_request(_{initial:[1,2], goal_counts:[2,1]}, Q),
    assertion(Q.planner == search),
    assertion(Q.model == paper),
    assertion(Q.goal == [small, small]),
    assertion(Q.scale.name == paper).

test(bad_scenario_entry, [error(qgolog(bad_scenario(_, _)))]) :-
    solve_scenario(_{initial:[1,2], goal:[small]}, _).

test(scenario_of_a_wrong_type, [error(type_error(qgolog_scenario, 42))]) :-
    scenario_request(42, _).

test(bad_scenario_message_is_one_sentence) :-
    catch(solve_scenario(_{initial:[1,2], goal:[small]}, _), E, true),
    message_to_codes(E, Codes),
    assertion(\+ memberchk(0'\n, Codes)),
    assertion(last(Codes, 0'.)).

test(version_is_the_one_of_pack_pl) :-
    qgolog_version(V),
    top_file('pack.pl', PackFile),
    setup_call_cleanup(open(PackFile, read, In),
                       read_pack_version(In, V1),
                       close(In)),
    assertion(V == V1),
    atomic_list_concat(Parts, '.', V),
    assertion(length(Parts, 3)),
    assertion(forall(member(P, Parts), atom_number(P, _))).

:- end_tests(api).

read_pack_version(In, V) :-
    read_term(In, T, []),
    (   T == end_of_file
    ->  fail
    ;   T = version(V)
    ->  true
    ;   read_pack_version(In, V)
    ).

%   The text of an error as print_message/2 renders it.
message_to_codes(E, Codes) :-
    once(phrase(prolog:message(E), Lines)),
    with_output_to(codes(Codes0), print_message_lines(current_output, '', Lines)),
    strip_newlines(Codes0, Codes).

strip_newlines(Codes0, Codes) :-
    (   append(Codes1, [0'\n], Codes0)
    ->  strip_newlines(Codes1, Codes)
    ;   Codes = Codes0
    ).
