:- module(test_web, []).

/*  Tests of the web explorer: the JSON API over real HTTP (a server on a
    free port, started in setup and stopped in cleanup), bad input, the
    time limit, and the page in headless Chromium (test/e2e/).
*/

:- use_module(library(plunit)).
:- use_module(browser_support).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(socket)).
:- use_module(library(readutil)).
:- use_module(library(sgml)).
:- use_module(library(http/http_open)).
:- use_module(library(http/http_client)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/web/server)).

:- dynamic server_port/1.

start_server(Options) :-
    web_server_start([port(0)|Options], Port),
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

%   GET Path: the status and the body parsed as JSON (or the text).
get(Path, Status, Body) :-
    url(Path, URL),
    setup_call_cleanup(
        http_open(URL, In, [status_code(Status), header(content_type, Type)]),
        read_body(Type, In, Body),
        close(In)).

post(Path, Text, Status, Body) :-
    url(Path, URL),
    setup_call_cleanup(
        http_open(URL, In, [method(post), post(string('application/json', Text)),
                            status_code(Status), header(content_type, Type)]),
        read_body(Type, In, Body),
        close(In)).

post_json(Path, Dict, Status, Body) :-
    with_output_to(string(Text), json_write_dict(current_output, Dict, [width(0)])),
    post(Path, Text, Status, Body).

read_body(Type, In, Body) :-
    (   sub_atom(Type, _, _, _, json)
    ->  json_read_dict(In, Body, [value_string_as(atom)])
    ;   read_string(In, _, Body)
    ).

error_reply(Status, Body) :-
    between(400, 499, Status),
    is_dict(Body),
    get_dict(error, Body, Msg),
    atom_length(Msg, L),
    L > 10.

:- begin_tests(web_api, [ setup(start_server([])), cleanup(stop_server) ]).

test(scales) :-
    get('/api/scales', 200, Body),
    findall(N, ( member(S, Body.scales), N = S.name ), Names),
    assertion(memberchk(paper, Names)),
    assertion(memberchk(width3, Names)),
    Body.scales = [Paper|_],
    assertion(Paper.granularity == 4),
    assertion(length(Paper.qualities, 4)).

test(solve_table5) :-
    post_json('/api/solve', _{initial:[5,3,0,7,10], goal:['L','Z','S','S','L'],
                              trace:true}, Status, R),
    assertion(Status == 200),
    assertion(R.final == [8,0,3,4,10]),
    assertion(R.achieved == [false,true,true,true,true]),
    assertion(R.observed == [medium,small,zero,medium,large]),
    length(R.plan, Moves),
    assertion(R.moves == Moves),
    length(R.trace, Steps),
    assertion(Steps =:= Moves + 1),
    R.trace = [S0|_],
    assertion(S0.action == null),
    assertion(S0.counts == [5,3,0,7,10]).

test(solve_table3_goal_counts) :-
    post_json('/api/solve', _{initial:[7,2,0,11,6], goal_counts:[4,3,8,8,3]}, 200, R),
    assertion(R.final == [4,3,8,8,3]),
    assertion(R.goal == [small,small,medium,medium,small]).

test(solve_named_scale) :-
    post_json('/api/solve', _{initial:[3,9,0,6], goal:[m,s,s,m], scale:width3}, 200, R),
    assertion(R.scale == width3),
    assertion(R.qualities == [zero,small,medium,large]).

test(solve_scale_object) :-
    Scale = _{name:tiny, qualities:[_{name:zero,min:0,max:0}, _{name:small,min:1,max:2},
                                    _{name:large,min:3,max:4}]},
    post_json('/api/solve', _{initial:[4,0], goal:[s,s], scale:Scale}, Status, R),
    assertion(Status == 200),
    assertion(R.scale == tiny).

test(beliefs_table1) :-
    get('/api/beliefs?count=11', 200, T),
    assertion(T.observed == large),
    length(T.rows, 13),
    T.rows = [R12, R11, R10|_],
    assertion(R12.count == 12),
    assertion(R12.degrees == null),
    assertion(R11.degrees.large =:= 1),
    assertion(R10.degrees.large =:= 0.75),
    assertion(R10.degrees.medium =:= 0.25),
    last(T.rows, R0),
    assertion(R0.count == 0),
    assertion(R0.degrees.zero =:= 0.75),
    assertion(R0.degrees.small =:= 0.25).

test(beliefs_other_scale) :-
    get('/api/beliefs?count=3&scale=width3', 200, T),
    assertion(T.scale == width3),
    length(T.rows, 10).

test(tree_json) :-
    get('/api/tree?initial=5,3,0,7,10&goal=L,Z,S,S,L&depth=1', 200, T),
    length(T.children, 16),
    include([C]>>get_dict(on_plan, C, true), T.children, [OnPlan]),
    assertion(OnPlan.path == [[2,1]]),
    assertion(T.on_plan == true),
    assertion(T.plan = [[2,1]|_]),
    T.children = [First|_],
    assertion(First.action == [1,2]),
    assertion(First.elided == 16).

test(tree_svg) :-
    get('/api/tree?initial=7,2,0,11,6&goal=S,S,M,M,S&depth=2&format=svg', 200, SVG),
    string(SVG),
    setup_call_cleanup(open_string(SVG, In),
                       load_structure(In, [element(svg, _, _)], [dialect(xml), space(remove)]),
                       close(In)).

test(membership_svg) :-
    get('/api/figure/membership.svg?scale=fine', 200, SVG),
    once(sub_string(SVG, _, _, _, "fine scale")).

test(page) :-
    get('/', 200, HTML),
    once(sub_string(HTML, _, _, _, "QGolog explorer")),
    get('/app.js', 200, JS),
    once(sub_string(JS, _, _, _, "/api/solve")),
    get('/style.css', 200, _).

:- end_tests(web_api).

:- begin_tests(web_bad_input, [ setup(start_server([])), cleanup(stop_server) ]).

test(malformed_json) :-
    post('/api/solve', "{\"initial\": [1,2", Status, Body),
    assertion(Status == 400),
    assertion(error_reply(Status, Body)),
    assertion(sub_atom(Body.error, _, _, _, 'JSON')).

test(not_an_object) :-
    post('/api/solve', "[1,2,3]", 400, Body),
    assertion(error_reply(400, Body)).

test(wrong_types) :-
    post_json('/api/solve', _{initial:abc, goal:[s]}, 400, B1),
    assertion(sub_atom(B1.error, _, _, _, initial)),
    post_json('/api/solve', _{initial:[1,x], goal:[s,s]}, 400, B2),
    assertion(sub_atom(B2.error, _, _, _, x)),
    post_json('/api/solve', _{initial:[1,2], goal:[s,s], trace:7}, 400, B3),
    assertion(sub_atom(B3.error, _, _, _, trace)),
    post_json('/api/solve', _{initial:[1,2], goal:[s,q]}, 400, B4),
    assertion(sub_atom(B4.error, _, _, _, q)).

test(unknown_values) :-
    post_json('/api/solve', _{initial:[1,2], goal:[s,s], planner:'halt'}, 400, B1),
    assertion(sub_atom(B1.error, _, _, _, halt)),
    post_json('/api/solve', _{initial:[1,2], goal:[s,s], scale:nosuch}, 400, B2),
    assertion(sub_atom(B2.error, _, _, _, nosuch)),
    post_json('/api/solve', _{initial:[1,2], goal:[s,s], goal_fn:x}, 400, B3),
    assertion(sub_atom(B3.error, _, _, _, goal_fn)).

test(count_above_scale) :-
    post_json('/api/solve', _{initial:[13,2], goal:[s,s]}, 400, B),
    assertion(sub_atom(B.error, _, _, _, '13')).

%   The server answers from the Content-Length header, without reading
%   the body; a raw socket sends the header and a little of the body.
test(oversized_body) :-
    server_port(Port),
    tcp_connect(localhost:Port, Stream, []),
    format(Stream, "POST /api/solve HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\nContent-Length: 1100000\r\nConnection: close\r\n\r\n{\"initial\": [1", []),
    flush_output(Stream),
    read_string(Stream, _, Reply),
    close(Stream, [force(true)]),
    assertion(sub_string(Reply, 0, _, _, "HTTP/1.1 413")),
    once(sub_string(Reply, B, 4, _, "\r\n\r\n")),
    B1 is B + 4,
    sub_string(Reply, B1, _, 0, JSONText),
    atom_json_dict(JSONText, Body, []),
    assertion(sub_string(Body.error, _, _, _, "1 MB")).

test(unknown_routes) :-
    get('/api/nope', 404, B1),
    assertion(error_reply(404, B1)),
    get('/nope.html', 404, B2),
    assertion(error_reply(404, B2)),
    get('/../prolog/qgolog/web/server.pl', S3, _),
    assertion(between(400, 499, S3)).

test(solve_needs_post) :-
    get('/api/solve', 405, B),
    assertion(error_reply(405, B)).

test(bad_parameters) :-
    get('/api/beliefs?count=abc', 400, B1),
    assertion(sub_atom(B1.error, _, _, _, count)),
    get('/api/beliefs?count=13', 400, B2),
    assertion(sub_atom(B2.error, _, _, _, '13')),
    get('/api/beliefs', 400, B3),
    assertion(sub_atom(B3.error, _, _, _, missing)),
    get('/api/tree?initial=1,2&goal=s,s&depth=9', 400, B4),
    assertion(sub_atom(B4.error, _, _, _, depth)),
    get('/api/tree?initial=1,2', 400, B5),
    assertion(sub_atom(B5.error, _, _, _, goal)),
    get('/api/tree?initial=1,2&goal=s,s&focus=zz', 400, B6),
    assertion(sub_atom(B6.error, _, _, _, focus)).

:- end_tests(web_bad_input).

:- begin_tests(web_time_limit, [ setup(start_server([time_limit(0.5)])),
                                 cleanup(stop_server) ]).

%   A goal no plan reaches makes the engine planner explore its whole
%   node budget (25,000 situations of 8 columns): seconds on any machine,
%   far more than half a second.
test(slow_solve_is_answered_and_server_lives) :-
    post_json('/api/solve', _{initial:[3,3,3,3,3,3,3,3], goal:[l,l,l,l,l,l,l,z],
                              planner:engine},
              Status, Body),
    assertion(Status == 503),
    assertion(sub_atom(Body.error, _, _, _, 'time limit')),
    get('/api/scales', 200, _).

:- end_tests(web_time_limit).

%   The browser test: node test/e2e/explorer.test.js URL.  It needs
%   Chromium and playwright-core (test/e2e/setup.sh installs them); without
%   them it is skipped with a message, except in CI, where it must run.

:- begin_tests(web_browser, [ condition(browser_ready("of the explorer")),
                              setup(start_server([])), cleanup(stop_server) ]).

test(explorer_table5) :-
    url('/', URL),
    browser_script_status('explorer.test.js', URL, Status),
    assertion(Status == 0).

:- end_tests(web_browser).
