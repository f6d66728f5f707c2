:- module(test_web_hardening, []).

/*  Issue 13, the web explorer: the API refuses impossible plans and
    Prolog number syntax as counts, names a repeated JSON key; the page's
    items run in headless Chromium (test/e2e/hardening.test.js), skipped
    with a message where Chromium or playwright-core is missing (run
    test/e2e/setup.sh), except in CI.
*/

:- use_module(library(plunit)).
:- use_module(browser_support).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(http/http_open)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/web/server)).

:- dynamic server_port/1.

start_server :-
    web_server_start([port(0)], Port),
    retractall(server_port(_)),
    assertz(server_port(Port)).

stop_server :-
    (   retract(server_port(Port))
    ->  web_server_stop(Port)
    ;   true
    ).

url(Path, URL) :-
    server_port(Port),
    format(atom(URL), 'http://127.0.0.1:~w~w', [Port, Path]).

get_json(Path, Status, Body) :-
    url(Path, URL),
    setup_call_cleanup(
        http_open(URL, In, [status_code(Status)]),
        json_read_dict(In, Body, [value_string_as(atom)]),
        close(In)).

post_text(Path, Text, Status, Body) :-
    url(Path, URL),
    setup_call_cleanup(
        http_open(URL, In, [method(post), post(string('application/json', Text)),
                            status_code(Status)]),
        json_read_dict(In, Body, [value_string_as(atom)]),
        close(In)).

tree_path(Plan, Path) :-
    format(atom(Path), '/api/tree?initial=5,3,0,7,10&goal=L,Z,S,S,L&plan=~w', [Plan]).

:- begin_tests(web_hardening, [ setup(start_server), cleanup(stop_server) ]).

test(tree_refuses_impossible_plans,
     [ forall(member(Plan-Part,
                     [ '9-1'-"move 1, 9-1, names a column that does not exist (there are 5)",
                       '1-1'-"move 1, 1-1, moves a block from a column to itself",
                       '3-1'-"move 1, 3-1, is impossible: the robot believes column 3 is empty then",
                       '2-1,2-1,2-1,2-1'-"move 4, 2-1, is impossible: the robot believes column 2 is empty then"
                     ])) ]) :-
    tree_path(Plan, Path),
    get_json(Path, Status, Body),
    assertion(Status == 400),
    assertion(sub_atom(Body.error, _, _, _, Part)).

test(tree_refuses_impossible_focus) :-
    get_json('/api/tree?initial=5,3,0,7,10&goal=L,Z,S,S,L&focus=3-2', Status, Body),
    assertion(Status == 400),
    assertion(sub_atom(Body.error, _, _, _, 'parameter "focus": move 1, 3-2, is impossible')).

test(tree_accepts_possible_plan) :-
    tree_path('2-1,4-1,4-1', Path),
    get_json(Path, 200, Body),
    assertion(Body.plan == [[2,1],[4,1],[4,1]]).

test(counts_are_digits, [forall(member(Text, ['0x5', '5_000', '1.0e1', '1r2']))]) :-
    format(atom(P1), '/api/beliefs?count=~w', [Text]),
    get_json(P1, S1, B1),
    assertion(S1 == 400),
    assertion(sub_atom(B1.error, _, _, _, 'parameter "count"')),
    format(atom(P2), '/api/tree?initial=~w,1&goal=S,S', [Text]),
    get_json(P2, S2, B2),
    assertion(S2 == 400),
    assertion(sub_atom(B2.error, _, _, _, 'parameter "initial"')).

test(duplicate_key_named) :-
    post_text('/api/solve', '{"initial":[1,2],"initial":[3,4],"goal":["S","S"]}', Status, Body),
    assertion(Status == 400),
    assertion(Body.error == 'The request body is not well-formed JSON: the key "initial" appears twice in one object.').

test(exact_model_reached_and_p_success) :-
    post_text('/api/solve', '{"initial":[5,3,0,7,10],"goal":["L","Z","S","S","L"],"planner":"robust","model":"probability"}',
              200, Body),
    assertion(Body.reached == false),
    assertion(Body.p_success =:= 0.25),
    assertion(Body.p_success_exact == '1/4').

test(huge_scale_object_refused) :-
    post_text('/api/solve', '{"initial":[1],"goal":["S"],"scale":{"qualities":[{"name":"zero","min":0,"max":0},{"name":"small","min":1,"max":1000000000}]}}',
              Status, Body),
    assertion(Status == 400),
    assertion(sub_atom(Body.error, _, _, _, 'above the limit of 10,000')).

:- end_tests(web_hardening).

%   The browser part.

:- begin_tests(web_hardening_browser, [ condition(browser_ready("of issue 13")),
                                        setup(start_server), cleanup(stop_server) ]).

test(explorer_hardening) :-
    url('/', URL),
    browser_script_status('hardening.test.js', URL, Status),
    assertion(Status == 0).

:- end_tests(web_hardening_browser).
